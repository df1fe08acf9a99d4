/*
 * camera_json.cpp: see camera_json.h.
 */
#include "view/camera_json.h"

#include <cmath>

#include "core/error.h"
#include "scene/scene_desc.h"

namespace icr::view {
namespace {

using json = nlohmann::json;

Vec3 read_vec3(const json& v, const char* field) {
  if (!v.is_array() || v.size() != 3) fail(std::string("camera.") + field + ": expected an array of 3 numbers");
  float xyz[3];
  for (int i = 0; i < 3; ++i) {
    if (!v[size_t(i)].is_number()) fail(std::string("camera.") + field + ": expected an array of 3 numbers");
    const double d = v[size_t(i)].get<double>();
    if (!std::isfinite(d) || std::abs(d) > 1e30) fail(std::string("camera.") + field + ": expected finite numbers");
    xyz[i] = float(d);
  }
  return {xyz[0], xyz[1], xyz[2]};
}

}  // namespace

CameraDesc camera_from_json(const std::string& body, const CameraDesc& current) {
  const json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) fail("camera: malformed JSON");
  if (!j.is_object()) fail("camera: expected a JSON object");
  CameraDesc c = current;
  for (const auto& [key, value] : j.items()) {
    if (key == "eye") {
      c.eye = read_vec3(value, "eye");
    } else if (key == "look_at") {
      c.look_at = read_vec3(value, "look_at");
    } else if (key == "up") {
      c.up = read_vec3(value, "up");
    } else if (key == "fov") {
      if (!value.is_number() || !std::isfinite(value.get<double>())) fail("camera.fov: expected a number of degrees");
      c.vfov_deg = float(value.get<double>());
    } else {
      fail("camera: unknown field '" + one_line(key.substr(0, 40)) + "' (expected eye, look_at, up, fov)");
    }
  }
  validate_camera(c, "camera");
  return c;
}

json camera_to_json(const CameraDesc& c) {
  return {{"eye", {c.eye.x, c.eye.y, c.eye.z}},
          {"look_at", {c.look_at.x, c.look_at.y, c.look_at.z}},
          {"up", {c.up.x, c.up.y, c.up.z}},
          {"fov", c.vfov_deg},
          {"width", c.width},
          {"height", c.height}};
}

}  // namespace icr::view
