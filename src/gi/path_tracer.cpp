/*
 * path_tracer.cpp: see path_tracer.h.
 */
#include "gi/path_tracer.h"

#include "core/sampling.h"

namespace icr {

Vec3 path_indirect_irradiance(const ShadingContext& ctx, const SurfacePoint& start, int bounces, UnitSquareSample first,
                              Rng& rng, RayCounts& counts) {
  // E = pi * L(w) under cosine sampling; L at each vertex = kd / pi * (E_direct + E_indirect).
  Vec3 throughput(kPi);  // pi from the cosine pdf of the first direction
  Vec3 result(0);
  SurfacePoint sp = start;
  for (int bounce = 0; bounce < bounces; ++bounce) {
    const UnitSquareSample uv = bounce == 0 ? first : UnitSquareSample{rng.uniform(), rng.uniform()};
    const Vec3 dir = Frame(sp.ns).to_world(cosine_hemisphere(uv.u, uv.v));
    if (dot(dir, sp.ng) <= 0) break;
    Hit hit;
    if (!ctx.accel.intersect(ctx.accel.offset_origin(sp.p, sp.ng, dir), dir, 1e30f, hit, RayKind::path, counts)) {
      result += throughput * ctx.lights.sky();  // escaped: the sky, which no vertex sampled
      break;
    }
    const SurfacePoint h = make_surface(ctx.scene, hit, dir, Texture::Detail::coarse);
    if (max_component(h.albedo) <= 0) break;
    const LightSample ls{rng.uniform(), rng.uniform(), rng.uniform()};
    const Vec3 reflect = h.albedo * (1.0f / kPi);
    const bool last = bounce + 1 == bounces;
    result += throughput * reflect *
              ctx.lights.irradiance(h.p, h.ns, h.ng, ls, counts, last ? Lights::Sky::sampled : Lights::Sky::via_hemisphere);
    throughput = throughput * reflect * kPi;  // next direction cosine-sampled: L cos / pdf = pi L
    sp = h;
  }
  return result;
}

}  // namespace icr
