/*
 * bsdf.cpp: see bsdf.h.
 */
#include "scene/bsdf.h"

#include <algorithm>
#include <cmath>

namespace icr {

float fresnel_dielectric(float cos_i, float eta) {
  cos_i = std::clamp(cos_i, 0.0f, 1.0f);
  const float sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return 1;
  const float cos_t = std::sqrt(1 - sin2_t);
  const float r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5f * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

bool refract(Vec3 wo, Vec3 n, float eta, Vec3& wt) {
  const float cos_i = dot(wo, n);
  const float sin2_t = std::max(0.0f, 1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return false;
  const float cos_t = std::sqrt(1 - sin2_t);
  wt = normalize(-wo / eta + n * (cos_i / eta - cos_t));
  return true;
}

Vec3 PhongLobe::eval(Vec3 n, Vec3 wo, Vec3 wi) const {
  if (dot(wi, n) <= 0) return Vec3(0);
  const float cos_alpha = std::max(0.0f, dot(wi, reflect(wo, n)));
  return ks * ((exponent + 2) / (2 * kPi) * std::pow(cos_alpha, exponent));
}

float PhongLobe::pdf(Vec3 n, Vec3 wo, Vec3 wi) const {
  const float cos_alpha = std::max(0.0f, dot(wi, reflect(wo, n)));
  return (exponent + 1) / (2 * kPi) * std::pow(cos_alpha, exponent);
}

Vec3 PhongLobe::sample(Vec3 n, Vec3 wo, float u, float v) const {
  const float cos_alpha = std::pow(1 - u, 1 / (exponent + 1));  // 1 - u: never 0, so never pow(0, x)
  const float sin_alpha = std::sqrt(std::max(0.0f, 1 - cos_alpha * cos_alpha));
  const float phi = 2 * kPi * v;
  const Frame frame(reflect(wo, n));
  return normalize(frame.to_world(Vec3(sin_alpha * std::cos(phi), sin_alpha * std::sin(phi), cos_alpha)));
}

Vec3 PhongLobe::weight(Vec3 n, Vec3 wi) const {
  const float cos_i = dot(wi, n);
  if (cos_i <= 0) return Vec3(0);
  return ks * ((exponent + 2) / (exponent + 1) * cos_i);
}

SpecularEvent dielectric_event(Vec3 wo, Vec3 n, bool entering, float ior, Vec3 ks, Vec3 tf, float u) {
  const float eta = entering ? ior : 1 / ior;  // transmitted side over wo's side
  const float f = fresnel_dielectric(dot(wo, n), eta);
  Vec3 wt;
  if (u < f || !refract(wo, n, eta, wt)) return {reflect(wo, n), ks, false};
  // Radiance from the far side is compressed or spread by the squared index ratio.
  return {wt, tf * (1 / (eta * eta)), true};
}

}  // namespace icr
