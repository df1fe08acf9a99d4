/*
 * camera_path.h: the radiance one camera ray brings back, for tile_trace's camera samples.
 *
 * The ray follows specular chains: at a mirror or a smooth dielectric it goes on in one sampled
 * direction, at a surface with a Phong lobe in a direction sampled from the lobe (bsdf.h), for
 * at most kMaxSpecularEvents such events. At every hit whose material has a diffuse part
 * (Kd > 0) that part's radiance Kd / pi * E is added, with E from `diffuse_irradiance`: direct
 * light plus indirect irradiance (the cache for --gi ic, a path for --gi path), as at any camera
 * hit. At a glossy vertex the lobe's direct light comes from two strategies weighed by the
 * power heuristic (Veach 1997): one light sample per emitter kind (area, sun, sky: lights.h)
 * through the lobe, and the lobe's own ray, whose emitter, sun or sky takes the complementary
 * weight; point and spot lights (delta lights, which no ray meets) through the lobe at their
 * directions, unweighted. Emission is counted in full where the ray arrives from the camera or a mirror or
 * dielectric (delta events, which no light sample finds light through; diffuse vertices count
 * light through direct lighting); a ray that escapes sees the sky, and after a specular or
 * glossy event the sun's disc as well.
 * The rays of the indirect estimates (hemisphere rays, paths) see only a surface's diffuse part
 * (no caustics), and shadow rays stop at every surface but a cut-out's holes.
 */
#pragma once
#include "accel/surface.h"
#include "core/rng.h"
#include "gi/context.h"

namespace icr {

constexpr int kMaxSpecularEvents = 8;

// A non-owning reference to the caller's estimator of E at one diffuse vertex:
// (surface point, distance travelled from the eye when seen through a specular event, else 0).
class DiffuseIrradiance {
 public:
  template <class F>
  DiffuseIrradiance(const F& estimate)  // NOLINT: converts from any callable, like std::function_ref
      : estimate_(&estimate), call_([](const void* f, const SurfacePoint& sp, float chain_length) {
          return (*static_cast<const F*>(f))(sp, chain_length);
        }) {}
  Vec3 operator()(const SurfacePoint& sp, float chain_length) const { return call_(estimate_, sp, chain_length); }

 private:
  const void* estimate_;
  Vec3 (*call_)(const void*, const SurfacePoint&, float);
};

// Radiance along the camera ray from `origin` in unit direction `dir`; the specular events
// draw from a stream of their own keyed by `events_key` (one per camera sample), not from the
// estimates' stream. Every ray of the chain is counted as a primary ray.
Vec3 camera_path_radiance(const ShadingContext& ctx, Vec3 origin, Vec3 dir, const DiffuseIrradiance& diffuse_irradiance,
                          uint32_t events_key, RayCounts& counts);
// The same, from a camera ray already cast (Accel::intersect_coherent), whose hit it starts at.
Vec3 camera_path_radiance(const ShadingContext& ctx, const RayQuery& cast, const DiffuseIrradiance& diffuse_irradiance,
                          uint32_t events_key, RayCounts& counts);

}  // namespace icr
