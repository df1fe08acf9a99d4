/*
 * tile_trace.cpp: see tile_trace.h.
 */
#include "tasks/tile_trace.h"

#include "core/rng.h"
#include "core/sampling.h"
#include "gi/path_tracer.h"
#include "tasks/camera_path.h"
#include "tasks/cached_indirect.h"

namespace icr {
namespace {

// A 2D sample for stratum i of n (stratified when n is a perfect square, else random).
void sample_2d(int i, int n, uint32_t scramble, Rng& rng, float& u, float& v) {
  const int side = int(std::lround(std::sqrt(double(n))));
  if (side * side == n && side > 1) {
    int sx, sy;
    stratum_2d(i, side, scramble, sx, sy);
    u = (float(sx) + rng.uniform()) / float(side);
    v = (float(sy) + rng.uniform()) / float(side);
  } else {
    u = rng.uniform();
    v = rng.uniform();
  }
}

Vec3 shade_camera_sample(const PassContext& pass, int px, int py, int sample, ThreadStats& stats) {
  const ShadingContext& ctx = pass.shading;
  const RenderSettings& s = ctx.settings;
  const uint32_t pixel_key = uint32_t(py) * uint32_t(ctx.camera.width()) + uint32_t(px);
  Rng rng(pixel_key, uint32_t(sample), 0xca3e + s.seed * 0x9e3779b9u);
  const int spp = s.samples_per_pixel();
  float jx, jy;
  sample_2d(sample, spp, pixel_key, rng, jx, jy);
  const Vec3 dir = ctx.camera.direction(float(px) + jx, float(py) + jy);
  const int light_samples = s.light_samples;
  const int strata = spp * light_samples;
  const bool indirect_follows = s.bounces > 0 && s.gi != GiMode::none;
  const Lights::Sky sky = indirect_follows ? Lights::Sky::via_hemisphere : Lights::Sky::sampled;
  // E at each diffuse vertex of the camera path (camera_path.h).
  const auto diffuse_irradiance = [&](const SurfacePoint& sp, float chain_length) {
    Vec3 e(0);
    for (int l = 0; l < light_samples; ++l) {
      LightSample ls{};
      sample_2d(sample * light_samples + l, strata, pixel_key ^ 0x9e3779b9u, rng, ls.u, ls.v);
      ls.pick = rng.uniform();
      e += ctx.lights.irradiance(sp.p, sp.ns, sp.ng, ls, stats.rays, sky);
    }
    e *= 1.0f / float(light_samples);
    if (s.bounces > 0) {
      if (s.gi == GiMode::ic) e += cached_indirect(pass, sp, 0, stats, chain_length);
      else if (s.gi == GiMode::path) e += path_indirect_irradiance(ctx, sp, s.bounces, rng, stats.rays);
    }
    return e;
  };
  const uint32_t events_key = hash_combine(hash_combine(pixel_key, uint32_t(sample)), s.seed);
  return camera_path_radiance(ctx, ctx.camera.eye(), dir, diffuse_irradiance, events_key, stats.rays);
}

// Overture: only what the cache needs at a camera hit, nothing on film.
void prime_cache_at(const PassContext& pass, int px, int py, ThreadStats& stats) {
  const ShadingContext& ctx = pass.shading;
  const Vec3 dir = ctx.camera.direction(float(px) + 0.5f, float(py) + 0.5f);
  Hit hit;
  if (!ctx.accel.intersect(ctx.camera.eye(), dir, 1e30f, hit, RayKind::primary, stats.rays)) return;
  const SurfacePoint sp = make_surface(ctx.scene, hit, dir);
  if (max_component(sp.albedo) > 0) cached_indirect(pass, sp, 0, stats);
}

}  // namespace

void trace_tile(const PassContext& pass, const Tile& tile) {
  ThreadStats& stats = pass.stats->local();
  if (!pass.film) {
    for (int y = tile.y0; y < tile.y1; y += pass.stride)
      for (int x = tile.x0; x < tile.x1; x += pass.stride) prime_cache_at(pass, x, y, stats);
    return;
  }
  const RenderSettings& s = pass.shading.settings;
  const int spp = s.samples_per_pixel();
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) {
      Vec3 sum(0);
      for (int i = 0; i < spp; ++i) sum += shade_camera_sample(pass, x, y, i, stats);
      pass.film->at(x, y) = sum * (1.0f / float(spp));
    }
}

}  // namespace icr
