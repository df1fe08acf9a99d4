/*
 * lights.cpp: see lights.h.
 */
#include "light/lights.h"

#include <algorithm>

#include "core/sampling.h"

namespace icr {

Lights::Lights(const Scene& scene, const Accel& accel, const SunDesc& sun, Vec3 sky)
    : scene_(scene), accel_(accel), groups_(scene), sun_(sun.enabled ? sun : scene.sun), sky_(sky) {
  if (sun_.enabled) {
    sun_frame_ = Frame(sun_.direction);
    sun_cos_max_ = std::cos(sun_.angular_radius_deg * kPi / 180.0f);
    sun_solid_angle_ = 2 * kPi * (1 - sun_cos_max_);
  }
}

size_t Lights::light_count() const {
  return groups_.groups().size() + scene_.point_lights.size() + (sun_.enabled ? 1 : 0) + (max_component(sky_) > 0 ? 1 : 0);
}

Vec3 Lights::emitted(uint32_t tri, Vec3 toward_viewer) const {
  const Material& m = scene_.materials[scene_.tri_material[tri]];
  if (!m.emissive() || dot(scene_.geometric_normal(tri), toward_viewer) <= 0) return Vec3(0);
  return m.ke;
}

Vec3 Lights::irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts, Sky sky) const {
  Vec3 e(0);
  if (!groups_.empty()) e += area_irradiance(p, n, ng, s, counts);
  if (sun_.enabled) e += sun_irradiance(p, n, ng, s, counts);
  if (!scene_.point_lights.empty()) e += point_irradiance(p, n, ng, counts);
  if (sky == Sky::sampled && max_component(sky_) > 0) e += sky_irradiance(p, n, ng, s, counts);
  return e;
}

Vec3 Lights::area_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const {
  const GroupChoice choice = groups_.choose(p, n, s.pick);
  if (!(choice.probability > 0)) return Vec3(0);  // nothing can light p: no ray
  if (cone_from(groups_.groups()[choice.group], p)) return cone_irradiance(choice, p, n, ng, s, counts);
  return triangle_irradiance(choice, p, n, ng, s, counts);
}

bool Lights::cone_from(const EmitterGroup& g, Vec3 p) const {
  const Vec3 to_center = g.center - p;
  // Near its bounding sphere the cone widens to a hemisphere and most of it misses the group.
  constexpr float kConeMinDistance = 1.05f;
  return g.cone_sampled && dot(to_center, to_center) > (kConeMinDistance * g.radius) * (kConeMinDistance * g.radius);
}

float Lights::cone_one_minus_cos(const EmitterGroup& g, Vec3 origin) const {
  const Vec3 to_center = g.center - origin;
  const float sin2_max = std::min(1.0f, g.radius * g.radius / dot(to_center, to_center));
  // 1 - cos, written so that it keeps its digits when the cone is narrow (a small, far light).
  return sin2_max / (1 + std::sqrt(1 - sin2_max));
}

Vec3 Lights::cone_irradiance(const GroupChoice& choice, Vec3 p, Vec3 n, Vec3 ng, const LightSample& s,
                             RayCounts& counts) const {
  const EmitterGroup& g = groups_.groups()[choice.group];
  // The cone is the one seen from the ray's offset origin: seen from p, rays leaving the
  // offset origin would meet a slightly larger sphere (the shift is towards the light).
  const Vec3 origin = accel_.offset_origin(p, ng, g.center - p);
  const Vec3 to_center = g.center - origin;
  const float distance2 = dot(to_center, to_center);
  const float distance = std::sqrt(distance2);
  const float sin2_max = std::min(1.0f, g.radius * g.radius / distance2);
  // 1 - cos, written so that it keeps its digits when the cone is narrow (a small, far light).
  const float one_minus_cos_max = sin2_max / (1 + std::sqrt(1 - sin2_max));
  const Vec3 wi = Frame(to_center / distance).to_world(uniform_cone_from_height(s.u, s.v, one_minus_cos_max));
  const float cos_surface = dot(n, wi);
  if (cos_surface <= 0 || dot(ng, wi) <= 0) return Vec3(0);
  // Up to the bounding sphere, an occlusion ray (any hit ends it, cheaper than the closest);
  // then through the sphere, the closest hit, which must be this group's front side.
  const float sphere_entry = std::max(0.0f, (distance - g.radius) * (1 - 1e-4f));
  if (sphere_entry > 0 && accel_.occluded(origin, wi, sphere_entry, RayKind::shadow, counts)) return Vec3(0);
  Hit hit;
  if (!accel_.intersect(origin + wi * sphere_entry, wi, distance + g.radius - sphere_entry, hit, RayKind::shadow, counts))
    return Vec3(0);
  if (groups_.group_of(hit.tri) != choice.group || dot(hit.geometric_normal, wi) >= 0) return Vec3(0);
  const float solid_angle = 2 * kPi * one_minus_cos_max;
  return scene_.material(hit.tri).ke * (cos_surface * solid_angle / choice.probability);
}

Vec3 Lights::triangle_irradiance(const GroupChoice& choice, Vec3 p, Vec3 n, Vec3 ng, const LightSample& s,
                                 RayCounts& counts) const {
  float u = s.u;  // chooses the triangle, then places the point in it (triangle_by_power)
  const EmitterGroups::Triangle& em = groups_.triangle_by_power(groups_.groups()[choice.group], u);
  const EmitterGroups::Geometry& shape = groups_.geometry(em);
  float b0, b1;
  uniform_triangle(u, s.v, b0, b1);
  const Vec3 q = shape.a * b0 + shape.b * b1 + shape.c * (1 - b0 - b1);
  const Vec3 to_light = q - p;
  const float dist2 = dot(to_light, to_light);
  if (!(dist2 > 0)) return Vec3(0);
  const float dist = std::sqrt(dist2);
  const Vec3 wi = to_light / dist;
  const float cos_surface = dot(n, wi);
  const float cos_light = -dot(shape.normal, wi);
  if (cos_surface <= 0 || cos_light <= 0 || dot(ng, wi) <= 0) return Vec3(0);
  if (accel_.segment_occluded(p, ng, q, RayKind::shadow, counts)) return Vec3(0);
  const float pdf = choice.probability * em.pmf / em.area;  // per unit area
  return shape.ke * (cos_surface * cos_light / (dist2 * pdf));
}

Vec3 Lights::sun_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const {
  const Vec3 wi = sun_frame_.to_world(uniform_cone(s.u, s.v, sun_cos_max_));
  const float cos_surface = dot(n, wi);
  if (cos_surface <= 0 || dot(ng, wi) <= 0) return Vec3(0);
  if (accel_.occluded(accel_.offset_origin(p, ng, wi), wi, 1e30f, RayKind::shadow, counts)) return Vec3(0);
  return sun_.radiance * (cos_surface * sun_solid_angle_);
}

namespace {

// The sum over point and spot lights of weight(wi) I falloff cos / d^2 at p, with one shadow
// ray per light that `weight` does not zero (a lobe pointing away casts none).
template <class Weight>
Vec3 point_sum(const std::vector<PointLight>& point_lights, const Accel& accel, Vec3 p, Vec3 n, Vec3 ng,
               RayCounts& counts, const Weight& weight) {
  Vec3 e(0);
  for (const PointLight& light : point_lights) {
    const Vec3 to_light = light.position - p;
    const float dist2 = dot(to_light, to_light);
    if (!(dist2 > 0)) continue;
    const Vec3 wi = to_light / std::sqrt(dist2);
    const float cos_surface = dot(n, wi);
    if (cos_surface <= 0 || dot(ng, wi) <= 0) continue;
    float falloff = 1;
    if (light.cos_outer >= -1) {
      const float cos_axis = -dot(wi, light.axis);
      const float t = std::clamp((cos_axis - light.cos_outer) / std::max(1e-6f, light.cos_inner - light.cos_outer), 0.0f, 1.0f);
      falloff = t * t;
      if (falloff <= 0) continue;
    }
    const Vec3 w = weight(wi);
    if (max_component(w) <= 0) continue;
    if (accel.segment_occluded(p, ng, light.position, RayKind::shadow, counts)) continue;
    e += w * light.intensity * (cos_surface * falloff / dist2);
  }
  return e;
}

}  // namespace

Vec3 Lights::point_irradiance(Vec3 p, Vec3 n, Vec3 ng, RayCounts& counts) const {
  return point_sum(scene_.point_lights, accel_, p, n, ng, counts, [](Vec3) { return Vec3(1); });
}

Vec3 Lights::point_reflected(const PhongLobe& lobe, Vec3 wo, Vec3 p, Vec3 n, Vec3 ng, RayCounts& counts) const {
  if (scene_.point_lights.empty()) return Vec3(0);
  return point_sum(scene_.point_lights, accel_, p, n, ng, counts, [&](Vec3 wi) { return lobe.eval(n, wo, wi); });
}

Vec3 Lights::sky_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const {
  const Vec3 wi = Frame(n).to_world(cosine_hemisphere(s.u, s.v));
  if (dot(ng, wi) <= 0) return Vec3(0);
  if (accel_.occluded(accel_.offset_origin(p, ng, wi), wi, 1e30f, RayKind::shadow, counts)) return Vec3(0);
  return sky_ * kPi;  // L cos / pdf with pdf = cos / pi
}

bool Lights::has(Strategy k) const {
  switch (k) {
    case Strategy::area: return !groups_.empty();
    case Strategy::sun: return sun_.enabled;
    case Strategy::sky: return max_component(sky_) > 0;
  }
  return false;
}

Lights::DirectionSample Lights::sample_direction(Strategy k, Vec3 p, Vec3 n, Vec3 ng, const LightSample& s) const {
  DirectionSample d;
  d.kind = k;
  switch (k) {
    case Strategy::area:
      return area_direction(p, n, ng, s);
    case Strategy::sun:
      d.wi = sun_frame_.to_world(uniform_cone(s.u, s.v, sun_cos_max_));
      d.pdf = 1 / sun_solid_angle_;
      break;
    case Strategy::sky:
      d.wi = Frame(n).to_world(cosine_hemisphere(s.u, s.v));
      d.pdf = sky_pdf(n, d.wi);
      break;
  }
  if (dot(n, d.wi) <= 0 || dot(ng, d.wi) <= 0) d.pdf = 0;
  return d;
}

Lights::DirectionSample Lights::area_direction(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s) const {
  const GroupChoice choice = groups_.choose(p, n, s.pick);
  if (!(choice.probability > 0)) return {};
  const EmitterGroup& g = groups_.groups()[choice.group];
  DirectionSample d;
  d.group = choice.group;
  if (cone_from(g, p)) {
    d.cone = true;
    d.origin = accel_.offset_origin(p, ng, g.center - p);
    const Vec3 to_center = g.center - d.origin;
    d.distance = length(to_center);
    const float one_minus_cos_max = cone_one_minus_cos(g, d.origin);
    d.wi = Frame(to_center / d.distance).to_world(uniform_cone_from_height(s.u, s.v, one_minus_cos_max));
    d.pdf = choice.probability / (2 * kPi * one_minus_cos_max);
  } else {
    float u = s.u;  // as in triangle_irradiance
    const EmitterGroups::Triangle& em = groups_.triangle_by_power(g, u);
    const EmitterGroups::Geometry& shape = groups_.geometry(em);
    float b0, b1;
    uniform_triangle(u, s.v, b0, b1);
    d.tri = em.tri;
    d.origin = shape.a * b0 + shape.b * b1 + shape.c * (1 - b0 - b1);
    const Vec3 to_light = d.origin - p;
    const float dist2 = dot(to_light, to_light);
    if (!(dist2 > 0)) return {};
    d.wi = to_light / std::sqrt(dist2);
    const float cos_light = -dot(shape.normal, d.wi);
    if (cos_light <= 0) return {};
    d.pdf = choice.probability * em.pmf / em.area * dist2 / cos_light;
  }
  if (dot(n, d.wi) <= 0 || dot(ng, d.wi) <= 0) d.pdf = 0;
  return d;
}

Vec3 Lights::radiance_along(const DirectionSample& d, Vec3 p, Vec3 ng, RayCounts& counts) const {
  if (!(d.pdf > 0)) return Vec3(0);
  if (d.kind == Strategy::sun || d.kind == Strategy::sky) {
    if (accel_.occluded(accel_.offset_origin(p, ng, d.wi), d.wi, 1e30f, RayKind::shadow, counts)) return Vec3(0);
    return d.kind == Strategy::sun ? sun_.radiance : sky_;
  }
  if (!d.cone) {
    if (accel_.segment_occluded(p, ng, d.origin, RayKind::shadow, counts)) return Vec3(0);
    return scene_.material(d.tri).ke;
  }
  // As cone_irradiance: an occlusion ray up to the bounding sphere, the closest hit through it.
  const EmitterGroup& g = groups_.groups()[d.group];
  const float sphere_entry = std::max(0.0f, (d.distance - g.radius) * (1 - 1e-4f));
  if (sphere_entry > 0 && accel_.occluded(d.origin, d.wi, sphere_entry, RayKind::shadow, counts)) return Vec3(0);
  Hit hit;
  if (!accel_.intersect(d.origin + d.wi * sphere_entry, d.wi, d.distance + g.radius - sphere_entry, hit, RayKind::shadow,
                        counts) ||
      groups_.group_of(hit.tri) != d.group || dot(hit.geometric_normal, d.wi) >= 0)
    return Vec3(0);
  return scene_.material(hit.tri).ke;
}

float Lights::area_pdf(Vec3 p, Vec3 n, Vec3 ng, uint32_t tri, Vec3 q, Vec3 wi) const {
  const uint32_t group = groups_.group_of(tri);
  if (group == EmitterGroups::kNone) return 0;
  const float probability = groups_.probability(group, p, n);
  if (!(probability > 0)) return 0;
  const EmitterGroup& g = groups_.groups()[group];
  if (cone_from(g, p)) return probability / (2 * kPi * cone_one_minus_cos(g, accel_.offset_origin(p, ng, g.center - p)));
  const EmitterGroups::Triangle& em = groups_.triangle_of(tri);
  const float cos_light = std::fabs(dot(groups_.geometry(em).normal, wi));
  if (!(cos_light > 0)) return 0;
  const Vec3 d = q - p;
  return probability * em.pmf / em.area * dot(d, d) / cos_light;
}

}  // namespace icr
