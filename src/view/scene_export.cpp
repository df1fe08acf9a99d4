/*
 * scene_export.cpp: see scene_export.h.
 */
#include "view/scene_export.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace icr::view {

using json = nlohmann::ordered_json;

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
    for (size_t i = 0; i < root["meshes"].size() && i < desc_.meshes.size(); ++i)
      if (root["meshes"][i].is_object()) root["meshes"][i]["file"] = desc_.meshes[i].path.string();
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
