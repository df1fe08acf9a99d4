/*
 * camera.h: a pinhole camera.
 * Parameters: eye, look_at, up, vertical field of view in degrees (0, 180), image width and
 * height in pixels. Raster (0,0) is the top-left corner.
 */
#pragma once
#include "core/math.h"

namespace icr {

struct CameraDesc {
  Vec3 eye{0, 0, 0};
  Vec3 look_at{0, 0, -1};
  Vec3 up{0, 1, 0};
  float vfov_deg = 45.0f;
  int width = 600;
  int height = 400;
};

class Camera {
 public:
  explicit Camera(const CameraDesc& desc);
  // Unit direction through raster position (px, py), in pixels.
  Vec3 direction(float px, float py) const;
  Vec3 eye() const { return eye_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // World-space size of one pixel's footprint at the depth of `point` along the view axis:
  // 2 depth tan(fov / 2) / height.
  float pixel_footprint(Vec3 point) const;
  // The same at `distance` along a ray from the eye (seen through mirrors and glass).
  float pixel_footprint_at(float distance) const { return 2.0f * std::max(1e-6f, distance) * tan_half_ / float(height_); }

 private:
  Vec3 eye_, forward_, right_, up_;
  float tan_half_ = 1, aspect_ = 1;
  int width_ = 1, height_ = 1;
};

}  // namespace icr
