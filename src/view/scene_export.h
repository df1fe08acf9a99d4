/*
 * scene_export.h: GET /scene.json: the scene file as loaded, with the viewer's camera (eye,
 * look_at, up, fov) and the settings changed on the page (gi, bounces, accuracy,
 * noise_threshold) written in. Mesh files are written as the paths they resolved to, so the
 * downloaded file renders from any folder of the machine.
 */
#pragma once
#include <string>

#include "scene/scene_desc.h"

namespace icr::view {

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
