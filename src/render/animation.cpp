/*
 * animation.cpp: see animation.h.
 */
#include "render/animation.h"

#include <cstdio>

namespace icr {
namespace {

// Rotates v about the unit axis by angle (Rodrigues).
Vec3 rotate(Vec3 v, Vec3 axis, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(axis, v) * s + axis * (dot(axis, v) * (1 - c));
}

}  // namespace

CameraDesc camera_for_frame(const SceneDesc& desc, int frame, int frames, bool orbit) {
  CameraDesc camera = desc.camera;
  if (orbit) {
    const float angle = 2 * kPi * float(frame) / float(std::max(1, frames));
    camera.eye = desc.camera.look_at + rotate(desc.camera.eye - desc.camera.look_at, normalize(desc.camera.up), angle);
    return camera;
  }
  const auto& keys = desc.camera_path;
  if (keys.size() < 2 || frames < 2) return keys.empty() ? camera : keys.front().apply(camera);
  const float t = float(frame) / float(frames - 1) * float(keys.size() - 1);
  const size_t k = std::min(keys.size() - 2, size_t(t));
  const float u = t - float(k);
  camera.eye = keys[k].eye * (1 - u) + keys[k + 1].eye * u;
  camera.look_at = keys[k].look_at * (1 - u) + keys[k + 1].look_at * u;
  camera.up = keys[k].up * (1 - u) + keys[k + 1].up * u;
  return camera;
}

std::filesystem::path frame_path(const std::filesystem::path& output, int frame, int frames) {
  if (frames <= 1) return output;
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", frame + 1);
  auto name = output.stem().string() + number + output.extension().string();
  return output.parent_path() / name;
}

}  // namespace icr
