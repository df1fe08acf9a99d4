/*
 * format.h: numbers and vectors in messages, as a user would write them: 200, 39.3, 1e+30,
 * [0, 1, 0] (not 200.000000).
 */
#pragma once
#include <charconv>
#include <cstdio>
#include <string>

#include "core/math.h"

namespace icr {

// The shortest text that reads back as the same float: 200, 39.3, 0.1, 1e+30.
inline std::string number_text(float v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

// Rounded to `significant` digits, for derived values: 0.707, 30 (never "-0").
inline std::string number_text(float v, int significant) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, double(v));
  const std::string text = buffer;
  return text == "-0" ? "0" : text;
}

inline std::string vec3_text(Vec3 v) {
  return "[" + number_text(v.x) + ", " + number_text(v.y) + ", " + number_text(v.z) + "]";
}
inline std::string vec3_text(Vec3 v, int significant) {
  return "[" + number_text(v.x, significant) + ", " + number_text(v.y, significant) + ", " +
         number_text(v.z, significant) + "]";
}

}  // namespace icr
