/*
 * camera.cpp: see camera.h.
 */
#include "scene/camera.h"

namespace icr {

Camera::Camera(const CameraDesc& d) : eye_(d.eye), width_(d.width), height_(d.height) {
  forward_ = normalize(d.look_at - d.eye);
  right_ = normalize(cross(forward_, d.up));
  up_ = cross(right_, forward_);
  tan_half_ = std::tan(d.vfov_deg * kPi / 360.0f);
  aspect_ = float(d.width) / float(d.height);
}

Vec3 Camera::direction(float px, float py) const {
  const float sx = (2.0f * px / float(width_) - 1.0f) * tan_half_ * aspect_;
  const float sy = (1.0f - 2.0f * py / float(height_)) * tan_half_;
  return normalize(forward_ + right_ * sx + up_ * sy);
}

float Camera::pixel_footprint(Vec3 point) const {
  const float depth = std::max(1e-6f, dot(point - eye_, forward_));
  return 2.0f * depth * tan_half_ / float(height_);
}

}  // namespace icr
