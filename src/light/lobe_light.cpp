/*
 * lobe_light.cpp: see lobe_light.h.
 */
#include "light/lobe_light.h"

#include "core/sampling.h"

namespace icr {
namespace {

constexpr Lights::Strategy kStrategies[] = {Lights::Strategy::area, Lights::Strategy::sun, Lights::Strategy::sky};

}  // namespace

Vec3 lobe_light_sampled(const Lights& lights, const PhongLobe& lobe, const SurfacePoint& sp, Vec3 wo,
                        const LightSample& s, RayCounts& counts, bool weighted) {
  Vec3 sum(0);
  for (const Lights::Strategy k : kStrategies) {
    if (!lights.has(k)) continue;
    const Lights::DirectionSample d = lights.sample_direction(k, sp.p, sp.ns, sp.ng, s);
    if (!(d.pdf > 0)) continue;
    const Vec3 f = lobe.eval(sp.ns, wo, d.wi);
    if (max_component(f) <= 0) continue;  // no weight: no shadow ray
    const Vec3 arriving = lights.radiance_along(d, sp.p, sp.ng, counts);
    if (max_component(arriving) <= 0) continue;
    const float w = weighted ? power_heuristic(d.pdf, lobe.pdf(sp.ns, wo, d.wi)) : 1.0f;
    sum += f * arriving * (dot(sp.ns, d.wi) * w / d.pdf);
  }
  return sum + lights.point_reflected(lobe, wo, sp.p, sp.ns, sp.ng, counts);
}

float lobe_hit_weight(const Lights& lights, const SurfacePoint& sp, float lobe_pdf, uint32_t tri, Vec3 q, Vec3 wi) {
  return power_heuristic(lobe_pdf, lights.area_pdf(sp.p, sp.ns, sp.ng, tri, q, wi));
}

Vec3 lobe_escaped(const Lights& lights, const SurfacePoint& sp, float lobe_pdf, Vec3 dir) {
  const Vec3 sky = lights.sky() * power_heuristic(lobe_pdf, lights.sky_pdf(sp.ns, dir));
  const float sun_pdf = lights.sun_pdf(dir);
  if (!(sun_pdf > 0)) return sky;
  return sky + lights.sun_radiance() * power_heuristic(lobe_pdf, sun_pdf);
}

Vec3 lobe_direct(const Lights& lights, const Accel& accel, const PhongLobe& lobe, const SurfacePoint& sp, Vec3 wo,
                 const LightSample& s, float u, float v, RayCounts& counts, LobeTechnique technique) {
  const bool mis = technique == LobeTechnique::mis;
  Vec3 sum(0);
  if (technique != LobeTechnique::lobe_only) sum += lobe_light_sampled(lights, lobe, sp, wo, s, counts, mis);
  if (technique == LobeTechnique::light_only) return sum;
  // The lobe's ray never meets a delta light: alone, it takes their light from light sampling.
  if (technique == LobeTechnique::lobe_only) sum += lights.point_reflected(lobe, wo, sp.p, sp.ns, sp.ng, counts);
  const Vec3 wi = lobe.sample(sp.ns, wo, u, v);
  const Vec3 weight = lobe.weight(sp.ns, wi);
  if (dot(wi, sp.ng) <= 0 || max_component(weight) <= 0) return sum;
  const float pdf = lobe.pdf(sp.ns, wo, wi);
  Hit hit;
  if (!accel.intersect(accel.offset_origin(sp.p, sp.ng, wi), wi, 1e30f, hit, RayKind::shadow, counts))
    return sum + weight * (mis ? lobe_escaped(lights, sp, pdf, wi) : lights.escaped(wi));
  const Vec3 emitted = lights.emitted(hit.tri, -wi);
  if (max_component(emitted) <= 0) return sum;
  return sum + weight * emitted * (mis ? lobe_hit_weight(lights, sp, pdf, hit.tri, hit.position, wi) : 1.0f);
}

}  // namespace icr
