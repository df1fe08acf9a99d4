/*
 * lights.cpp: see lights.h.
 */
#include "light/lights.h"

#include <algorithm>
#include <set>

#include "core/sampling.h"

namespace icr {

Lights::Lights(const Scene& scene, const Accel& accel, const SunDesc& sun, Vec3 sky)
    : scene_(scene), accel_(accel), sun_(sun), sky_(sky) {
  double total = 0;
  for (uint32_t t = 0; t < scene.triangle_count(); ++t) {
    const Material& m = scene.materials[scene.tri_material[t]];
    if (!m.emissive()) continue;
    const Vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
    const float area = 0.5f * length(cross(b - a, c - a));
    emitters_.push_back({t, area});
    total += double(area) * double(luminance(m.ke) > 0 ? luminance(m.ke) : max_component(m.ke));
    cdf_.push_back(float(total));
  }
  pmf_.resize(emitters_.size());
  for (size_t i = emitters_.size(); i-- > 0;) {  // backwards: cdf_[i - 1] is still unnormalised
    const double prev = i == 0 ? 0.0 : double(cdf_[i - 1]);
    pmf_[i] = float((double(cdf_[i]) - prev) / total);
    cdf_[i] = float(double(cdf_[i]) / total);
  }
  if (!cdf_.empty()) cdf_.back() = 1.0f;
  if (sun_.enabled) {
    sun_frame_ = Frame(sun_.direction);
    sun_cos_max_ = std::cos(sun_.angular_radius_deg * kPi / 180.0f);
    sun_solid_angle_ = 2 * kPi * (1 - sun_cos_max_);
  }
}

size_t Lights::light_count() const {
  std::set<uint32_t> emissive_materials;
  for (const auto& e : emitters_) emissive_materials.insert(scene_.tri_material[e.tri]);
  return emissive_materials.size() + (sun_.enabled ? 1 : 0) + (max_component(sky_) > 0 ? 1 : 0);
}

Vec3 Lights::emitted(uint32_t tri, Vec3 toward_viewer) const {
  const Material& m = scene_.materials[scene_.tri_material[tri]];
  if (!m.emissive() || dot(scene_.geometric_normal(tri), toward_viewer) <= 0) return Vec3(0);
  return m.ke;
}

Vec3 Lights::irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts, Sky sky) const {
  Vec3 e(0);
  if (!emitters_.empty()) e += area_irradiance(p, n, ng, s, counts);
  if (sun_.enabled) e += sun_irradiance(p, n, ng, s, counts);
  if (sky == Sky::sampled && max_component(sky_) > 0) e += sky_irradiance(p, n, ng, s, counts);
  return e;
}

Vec3 Lights::area_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const {
  const size_t i = size_t(std::lower_bound(cdf_.begin(), cdf_.end(), s.pick) - cdf_.begin());
  const Emitter& em = emitters_[std::min(i, emitters_.size() - 1)];
  float b0, b1;
  uniform_triangle(s.u, s.v, b0, b1);
  const Vec3 a = scene_.vertex(em.tri, 0), b = scene_.vertex(em.tri, 1), c = scene_.vertex(em.tri, 2);
  const Vec3 q = a * b0 + b * b1 + c * (1 - b0 - b1);
  const Vec3 to_light = q - p;
  const float dist2 = dot(to_light, to_light);
  if (!(dist2 > 0)) return Vec3(0);
  const float dist = std::sqrt(dist2);
  const Vec3 wi = to_light / dist;
  const float cos_surface = dot(n, wi);
  const float cos_light = -dot(scene_.geometric_normal(em.tri), wi);
  if (cos_surface <= 0 || cos_light <= 0 || dot(ng, wi) <= 0) return Vec3(0);
  if (accel_.segment_occluded(p, ng, q, RayKind::shadow, counts)) return Vec3(0);
  const Vec3 ke = scene_.materials[scene_.tri_material[em.tri]].ke;
  const float pdf = pmf_[size_t(&em - emitters_.data())] / em.area;  // per unit area
  return ke * (cos_surface * cos_light / (dist2 * pdf));
}

Vec3 Lights::sun_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const {
  const Vec3 wi = sun_frame_.to_world(uniform_cone(s.u, s.v, sun_cos_max_));
  const float cos_surface = dot(n, wi);
  if (cos_surface <= 0 || dot(ng, wi) <= 0) return Vec3(0);
  if (accel_.occluded(accel_.offset_origin(p, ng, wi), wi, 1e30f, RayKind::shadow, counts)) return Vec3(0);
  return sun_.radiance * (cos_surface * sun_solid_angle_);
}

Vec3 Lights::sky_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const {
  const Vec3 wi = Frame(n).to_world(cosine_hemisphere(s.u, s.v));
  if (dot(ng, wi) <= 0) return Vec3(0);
  if (accel_.occluded(accel_.offset_origin(p, ng, wi), wi, 1e30f, RayKind::shadow, counts)) return Vec3(0);
  return sky_ * kPi;  // L cos / pdf with pdf = cos / pi
}

}  // namespace icr
