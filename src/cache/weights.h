/*
 * weights.h: Ward's (1988) record weight and validity, and the gradient-corrected estimate
 * (Ward & Heckbert 1992). Pure functions shared by every cache variant.
 *
 * Error of record i at point x with normal n:  e = |x - x_i| / R_i + sqrt(1 - n . n_i).
 * The record is valid when e < a (accuracy). Its weight 1/e - 1/a falls continuously to 0 at
 * the validity boundary, so interpolation has no seams where a record's influence ends.
 *
 * IrradianceSum is an interpolation in progress: the weighted sum of the records considered so
 * far and their weights. A lookup over several stores (the shared cache, then a tile's own
 * records in a deterministic pass) adds them all to one sum, in a fixed order.
 */
#pragma once
#include "cache/record.h"

namespace icr {

inline float ward_error(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, float radius) {
  float cos_term = std::max(0.0f, 1.0f - dot(n, ni));
  // The dot product of two equal unit vectors rounds to 1 - 1e-7, whose square root (3e-4)
  // would cap a record's weight at its own position; angles below 0.1 degrees count as 0.
  if (cos_term < 1e-6f) cos_term = 0;
  return length(x - xi) / radius + std::sqrt(cos_term);
}

// A record in front of x (it would leak light around a corner). Ward's test on
// d = (x - x_i) . (n + n_i) / 2, with a small tolerance relative to the record's radius.
inline bool record_in_front(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, float radius) {
  return dot(x - xi, (n + ni) * 0.5f) < -0.05f * radius;
}

inline float record_weight(float error, float accuracy) {
  return error < accuracy ? 1.0f / std::max(error, 1e-6f) - 1.0f / accuracy : 0.0f;
}

// Record (x_i, n_i, R_i)'s weight at (x, n): 0 where it is not valid (beyond a * R_i, its
// normal too different, or in front of x). The one rule every lookup applies.
inline float valid_weight(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, float radius, float accuracy) {
  const float error = ward_error(x, n, xi, ni, radius);
  if (error >= accuracy || record_in_front(x, n, xi, ni, radius)) return 0;
  const float w = record_weight(error, accuracy);
  return w > 0 ? w : 0;
}

// E_i + (n_i x n) . grad_r + (x - x_i) . grad_t, per channel.
inline Vec3 extrapolate(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, Vec3 irradiance, const Vec3 rot[3], const Vec3 trans[3]) {
  const Vec3 rotation = cross(ni, n);
  const Vec3 offset = x - xi;
  return {irradiance.x + dot(rotation, rot[0]) + dot(offset, trans[0]),
          irradiance.y + dot(rotation, rot[1]) + dot(offset, trans[1]),
          irradiance.z + dot(rotation, rot[2]) + dot(offset, trans[2])};
}

struct IrradianceSum {
  Vec3 weighted{0};
  float weight = 0;
  bool found() const { return weight > 0; }
  // The interpolated irradiance (call only when found()).
  Vec3 estimate() const { return vmax(weighted / weight, Vec3(0)); }
};

// Adds record i's gradient-corrected estimate at (x, n) with its weight w (> 0).
inline void add_weighted_record(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, float w, Vec3 irradiance, const Vec3 rot[3],
                                const Vec3 trans[3], IrradianceSum& sum) {
  sum.weighted += extrapolate(x, n, xi, ni, irradiance, rot, trans) * w;
  sum.weight += w;
}

// Adds record i's gradient-corrected estimate at (x, n) with its weight, when it is valid there.
inline void add_valid_record(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, float radius, float accuracy, Vec3 irradiance,
                             const Vec3 rot[3], const Vec3 trans[3], IrradianceSum& sum) {
  const float w = valid_weight(x, n, xi, ni, radius, accuracy);
  if (w == 0) return;
  add_weighted_record(x, n, xi, ni, w, irradiance, rot, trans, sum);
}

// The cheap first test of every lookup: beyond a * R_i the distance term alone reaches the
// threshold (the weight there is 0 anyway).
inline bool beyond_reach(Vec3 x, Vec3 xi, float radius, float accuracy) {
  const Vec3 d = x - xi;
  return dot(d, d) >= accuracy * accuracy * radius * radius;
}

// Record i's weight at (x, n) as a lookup computes it: the distance test first, then the whole
// validity test (0 where the record is not valid).
inline float lookup_weight(Vec3 x, Vec3 n, Vec3 xi, Vec3 ni, float radius, float accuracy) {
  return beyond_reach(x, xi, radius, accuracy) ? 0.0f : valid_weight(x, n, xi, ni, radius, accuracy);
}

}  // namespace icr
