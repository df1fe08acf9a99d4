/*
 * film.h: the image being rendered: linear RGB radiance per pixel, row-major, top row first.
 */
#pragma once
#include <vector>

#include "core/large_buffer.h"
#include "core/math.h"

namespace icr {

struct Film {
  int width = 0, height = 0;
  std::vector<Vec3, LargeBufferAllocator<Vec3>> pixels;
  Film() = default;
  Film(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h)) {}
  Vec3& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  const Vec3& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  Vec3 mean() const;
};

// Root-mean-square error over all pixels and channels, each pixel value first clamped to
// [0, clamp] (the convention of the pbrt-v2 comparison in the README). Sizes must match.
double rmse(const Film& a, const Film& b, float clamp = 1.0f);

}  // namespace icr
