/*
 * color.h: the sRGB transfer function (IEC 61966-2-1), per channel, for textures read as
 * sRGB and PNG images written as sRGB. Everything else in icrender is linear.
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

}  // namespace icr
