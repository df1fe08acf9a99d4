/*
 * texture.h: an RGB texture held in linear floats, read once with OpenImageIO.
 * 8-bit images (JPG, PNG) are sRGB-decoded on load; float images are taken as linear.
 * Lookups are bilinear with repeat wrapping; v = 0 is the bottom row (OBJ convention).
 */
#pragma once
#include <filesystem>
#include <vector>

#include "core/math.h"

namespace icr {

class Texture {
 public:
  // Throws InputError naming `path` (and `referrer`) when the file cannot be read.
  static Texture load(const std::filesystem::path& path, const std::string& referrer);
  Vec3 bilinear(float u, float v) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Vec3 texel(int x, int y) const { return pixels_[size_t(y) * size_t(width_) + size_t(x)]; }
  int width_ = 0, height_ = 0;
  std::vector<Vec3> pixels_;
};

float srgb_to_linear(float c);
float linear_to_srgb(float c);

}  // namespace icr
