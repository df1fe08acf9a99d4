/*
 * scene_export.cpp: see scene_export.h.
 */
#include "view/scene_export.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace icr::view {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

// The path with symbolic links resolved, as the kernel follows a relative path's ".." (through
// the link's target); the absolute path where that fails.
fs::path physical(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

}  // namespace

std::string mesh_reference(const fs::path& resolved, const std::string& written, const fs::path& scene_dir) {
  const fs::path mesh = physical(resolved);
  const fs::path relative = mesh.lexically_relative(physical(scene_dir.empty() ? fs::path(".") : scene_dir));
  const bool inside = !relative.empty() && *relative.begin() != "..";
  if (relative.empty() || (fs::path(written).is_absolute() && !inside)) return mesh.string();
  return relative.generic_string();
}

SceneExport::SceneExport(const SceneDesc& desc) : desc_(desc) {
  std::ifstream in(desc.file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  text_ = text.str();
}

std::string SceneExport::with(const CameraDesc& c, const RenderSettings& s) const {
  json root = json::parse(text_, nullptr, /*allow_exceptions=*/false);
  if (!root.is_object()) root = json::object();
  json& camera = root["camera"];
  camera["eye"] = {c.eye.x, c.eye.y, c.eye.z};
  camera["look_at"] = {c.look_at.x, c.look_at.y, c.look_at.z};
  camera["up"] = {c.up.x, c.up.y, c.up.z};
  camera["fov"] = c.vfov_deg;
  camera["width"] = desc_.camera.width;
  camera["height"] = desc_.camera.height;
  if (root.contains("meshes") && root["meshes"].is_array())
    for (size_t i = 0; i < root["meshes"].size() && i < desc_.meshes.size(); ++i) {
      json& mesh = root["meshes"][i];
      if (!mesh.is_object()) continue;
      const std::string written = mesh.contains("file") && mesh["file"].is_string() ? mesh["file"].get<std::string>() : "";
      mesh["file"] = mesh_reference(desc_.meshes[i].path, written, desc_.file.parent_path());
    }
  const RenderSettings& loaded = desc_.render;
  if (s.gi != loaded.gi || s.bounces != loaded.bounces || s.accuracy_in_use() != loaded.accuracy_in_use() ||
      s.noise_threshold != loaded.noise_threshold) {
    json& render = root["render"];
    render["gi"] = s.gi == GiMode::none ? "none" : s.gi == GiMode::ic ? "ic" : "path";
    render["bounces"] = s.bounces;
    render["accuracy"] = s.accuracy_in_use();
    render["noise_threshold"] = s.noise_threshold;
  }
  return root.dump(2) + "\n";
}

}  // namespace icr::view
