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

json parse_object(const std::string& body, const std::string& what) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::exception& e) {
    std::string reason = e.what();  // "[json.exception.parse_error.101] parse error at ..."
    if (reason.rfind("[json.exception.", 0) == 0 && reason.find("] ") != std::string::npos)
      reason = reason.substr(reason.find("] ") + 2);
    fail(what + ": malformed JSON: " + one_line(reason.substr(0, 160)));
  }
  if (!j.is_object()) fail(what + ": expected a JSON object");
  return j;
}

CameraDesc camera_from_json(const std::string& body, const CameraDesc& current) {
  const json j = parse_object(body, "camera");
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
