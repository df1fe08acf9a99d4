/*
 * camera_path.cpp: see camera_path.h.
 */
#include "gi/camera_path.h"

#include "light/lobe_light.h"
#include "scene/bsdf.h"

namespace icr {
namespace {

// The next event of a specular chain at `sp` (material `m`, which is specular or glossy).
SpecularEvent specular_event(const Material& m, const SurfacePoint& sp, const Hit& hit, Vec3 wo, Rng& rng) {
  switch (m.kind) {
    case SurfaceKind::mirror:
      return mirror_event(wo, sp.ns, sp.ks);
    case SurfaceKind::dielectric: {
      const bool entering = dot(hit.geometric_normal, wo) > 0;  // the side the winding normal faces is outside
      return dielectric_event(wo, sp.ns, entering, m.ior, m.ks, m.tf, rng.uniform());
    }
    case SurfaceKind::diffuse:
      break;
  }
  const PhongLobe lobe{sp.ks, sp.exponent};
  const float u = rng.uniform(), v = rng.uniform();
  SpecularEvent event;
  event.wi = lobe.sample(sp.ns, wo, u, v);
  event.weight = lobe.weight(sp.ns, event.wi);
  return event;
}

// The glossy vertex that a lobe's ray left, for the MIS weight of the light that ray reaches
// (none after a mirror or a dielectric: no light sample finds light through a delta event).
struct LobeOrigin {
  bool glossy = false;
  SurfacePoint sp;
  float pdf = 0;  // the lobe's pdf of the ray's direction
};

}  // namespace

Vec3 camera_path_radiance(const ShadingContext& ctx, Vec3 origin, Vec3 dir, const DiffuseIrradiance& diffuse_irradiance,
                          uint32_t events_key, RayCounts& counts) {
  RayQuery cast{origin, dir, 1e30f, false, Hit{}};
  cast.found = ctx.accel.intersect(origin, dir, cast.tfar, cast.hit, RayKind::primary, counts);
  return camera_path_radiance(ctx, cast, diffuse_irradiance, events_key, counts);
}

Vec3 camera_path_radiance(const ShadingContext& ctx, const RayQuery& cast, const DiffuseIrradiance& diffuse_irradiance,
                          uint32_t events_key, RayCounts& counts) {
  // The events' own stream: a --gi none render of the same seed takes the same chains as
  // --gi ic or path (whose indirect estimates draw from `rng`), so that their difference is the
  // indirect part alone (perf/ic_vs_path).
  Rng events_rng(events_key, 0x5bec, 0xc4a1);
  Vec3 radiance(0), throughput(1);
  float travelled = 0;
  Vec3 dir = cast.dir;
  Hit hit = cast.hit;
  bool found = cast.found;
  LobeOrigin from;
  for (int events = 0;; ++events) {
    if (!found) return radiance + throughput * (events == 0 ? ctx.lights.sky() : (from.glossy ? lobe_escaped(ctx.lights, from.sp, from.pdf, dir) : ctx.lights.escaped(dir)));
    travelled += hit.t;
    const SurfacePoint sp = make_surface(ctx.scene, hit, dir);
    Vec3 emitted = ctx.lights.emitted(hit.tri, -dir);
    if (from.glossy && max_component(emitted) > 0)
      emitted = emitted * lobe_hit_weight(ctx.lights, from.sp, from.pdf, hit.tri, hit.position, dir);
    radiance += throughput * emitted;
    if (max_component(sp.albedo) > 0)
      radiance += throughput * sp.albedo * diffuse_irradiance(sp, events == 0 ? 0.0f : travelled) * (1.0f / kPi);
    const Material& m = ctx.scene.material(hit.tri);
    if ((!m.specular() && !m.glossy()) || events == kMaxSpecularEvents) return radiance;
    const SpecularEvent event = specular_event(m, sp, hit, -dir, events_rng);
    from = LobeOrigin{};
    if (m.glossy()) {
      // The lobe's light by light sampling; the event's ray below brings the rest.
      const PhongLobe lobe{sp.ks, sp.exponent};  // per texel (Scene::terms)
      const LightSample ls{events_rng.uniform(), events_rng.uniform(), events_rng.uniform()};
      radiance += throughput * lobe_light_sampled(ctx.lights, lobe, sp, -dir, ls, counts);
      from = LobeOrigin{true, sp, lobe.pdf(sp.ns, -dir, event.wi)};
    }
    // A direction on the wrong side of the geometric surface (where the shading normal tilts
    // it there) carries nothing: the surface would block it.
    if ((dot(event.wi, sp.ng) < 0) != event.transmitted || max_component(event.weight) <= 0) return radiance;
    throughput = throughput * event.weight;
    const Vec3 origin = ctx.accel.offset_origin(sp.p, sp.ng, event.wi);
    dir = event.wi;
    found = ctx.accel.intersect(origin, dir, 1e30f, hit, RayKind::primary, counts);
  }
}

}  // namespace icr
