/*
 * sampling.cpp: see sampling.h.
 */
#include "core/sampling.h"
#include "core/rng.h"

namespace icr {

Vec3 cosine_hemisphere(float u, float v) {
  const float sin_theta = std::sqrt(u);
  const float cos_theta = std::sqrt(std::max(0.0f, 1.0f - u));
  const float phi = 2.0f * kPi * v;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

void uniform_triangle(float u, float v, float& b0, float& b1) {
  if (v > u) {
    b0 = u / 2;
    b1 = v - b0;
  } else {
    b1 = v / 2;
    b0 = u - b1;
  }
}

Vec3 uniform_cone(float u, float v, float cos_max) {
  const float cos_theta = 1.0f - u * (1.0f - cos_max);
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * kPi * v;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

Vec3 uniform_cone_from_height(float u, float v, float one_minus_cos_max) {
  const float h = u * one_minus_cos_max;  // 1 - cos(theta)
  const float sin_theta = std::sqrt(std::max(0.0f, h * (2 - h)));
  const float phi = 2.0f * kPi * v;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), 1 - h};
}

void stratum_2d(int i, int n, uint32_t scramble, int& sx, int& sy) {
  // A bijective scramble of [0, n*n): an affine permutation with an odd multiplier is not one
  // unless the multiplier is coprime to n*n, so use cyclic shifts instead: rows by one per-pixel
  // shift, columns by another plus the row index (a Latin-square offset). The n samples of one
  // row (i / n) share a stratum row, distinct per row, and cover its columns once each, so every
  // stratum comes exactly once.
  const int row = i / n, col = i % n;
  const uint32_t shift_x = hash_u32(scramble) % uint32_t(n);
  const uint32_t shift_y = hash_u32(scramble ^ 0x5bd1e995u) % uint32_t(n);
  sx = int((uint32_t(col) + shift_x + uint32_t(row)) % uint32_t(n));  // Latin-square offset per row
  sy = int((uint32_t(row) + shift_y) % uint32_t(n));
}

void progressive_2d(uint32_t i, uint32_t scramble, float& u, float& v) {
  // R2: the generalised golden ratio's reciprocal powers (Roberts 2018), in 32-bit fixed point so
  // that point i is exact for any i; the rotation (Cranley-Patterson) decorrelates pixels.
  constexpr uint32_t kA1 = 3242174889u;  // 2^32 / 1.32471795724474602596
  constexpr uint32_t kA2 = 2447445413u;  // 2^32 / 1.32471795724474602596^2
  const uint32_t x = hash_u32(scramble) + i * kA1;
  const uint32_t y = hash_u32(scramble ^ 0x68bc21ebu) + i * kA2;
  constexpr float kScale = 1.0f / 4294967296.0f;
  u = std::min(float(x >> 8) * (kScale * 256.0f), 0x1.fffffep-1f);
  v = std::min(float(y >> 8) * (kScale * 256.0f), 0x1.fffffep-1f);
}

}  // namespace icr
