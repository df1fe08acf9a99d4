/*
 * scene_export.h: GET /scene.json: the scene file as loaded, with the viewer's camera (eye,
 * look_at, up, fov) and the settings changed on the page (gi, bounces, accuracy,
 * noise_threshold) written in. Mesh files are written relative to the scene file's folder
 * (as found: a name the asset search path resolved is written as the way there from that folder),
 * so the downloaded file renders when saved in that folder and can be moved along with its
 * meshes; a mesh that the scene named by an absolute path outside its folder stays absolute.
 */
#pragma once
#include <filesystem>
#include <string>

#include "scene/scene_desc.h"

namespace icr::view {

// How the exported scene names mesh `resolved` (an existing file) that the scene file in
// `scene_dir` wrote as `written`: relative to scene_dir, unless `written` is absolute and the mesh
// lies outside scene_dir (then its absolute path).
std::string mesh_reference(const std::filesystem::path& resolved, const std::string& written,
                           const std::filesystem::path& scene_dir);

class SceneExport {
 public:
  // Reads the scene file once (it was loaded already, so it is valid JSON).
  explicit SceneExport(const SceneDesc& desc);
  std::string with(const CameraDesc& camera, const RenderSettings& settings) const;

 private:
  std::string text_;
  SceneDesc desc_;
};

}  // namespace icr::view
