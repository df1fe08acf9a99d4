/*
 * color.h: the sRGB transfer function (IEC 61966-2-1), per channel, for textures read as
 * sRGB and PNG images written as sRGB, and its slope (how much a screen magnifies a linear
 * value's error, for adaptive sampling). Everything else in icrender is linear.
 */
#pragma once
#include <cmath>

namespace icr {

inline float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline float linear_to_srgb(float c) {
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// d linear_to_srgb / dc at c >= 0: 12.92 on the linear segment, steep just above it.
inline double linear_to_srgb_slope(double c) {
  return c <= 0.0031308 ? 12.92 : 1.055 / 2.4 * std::pow(c, 1.0 / 2.4 - 1.0);
}

}  // namespace icr
