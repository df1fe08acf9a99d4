/*
 * tile_trace.cpp: see tile_trace.h.
 */
#include "tasks/tile_trace.h"

#include <chrono>

#include "core/rng.h"
#include "core/sampling.h"
#include "gi/path_tracer.h"
#include "tasks/cache_insert.h"
#include "tasks/irradiance_evaluate.h"

namespace icr {
namespace {

using Clock = std::chrono::steady_clock;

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

Vec3 shade_camera_sample(const FrameContext& frame, int px, int py, int sample, ThreadStats& stats) {
  const ShadingContext& ctx = frame.shading;
  const RenderSettings& s = ctx.settings;
  const uint32_t pixel_key = uint32_t(py) * uint32_t(ctx.camera.width()) + uint32_t(px);
  Rng rng(pixel_key, uint32_t(sample), 0xca3e + s.seed * 0x9e3779b9u);
  const int spp = s.gi == GiMode::path ? s.path_spp : s.spp;
  float jx, jy;
  sample_2d(sample, spp, pixel_key, rng, jx, jy);
  const Vec3 dir = ctx.camera.direction(float(px) + jx, float(py) + jy);
  Hit hit;
  if (!ctx.accel.intersect(ctx.camera.eye(), dir, 1e30f, hit, RayKind::primary, stats.rays)) return ctx.lights.sky();
  const SurfacePoint sp = make_surface(ctx.scene, hit, dir);
  Vec3 radiance = ctx.lights.emitted(hit.tri, -dir);
  if (max_component(sp.albedo) <= 0) return radiance;

  Vec3 e(0);
  const int light_samples = s.light_samples;
  const int strata = spp * light_samples;
  const bool indirect_follows = s.bounces > 0 && s.gi != GiMode::none;
  const Lights::Sky sky = indirect_follows ? Lights::Sky::via_hemisphere : Lights::Sky::sampled;
  for (int l = 0; l < light_samples; ++l) {
    LightSample ls{};
    sample_2d(sample * light_samples + l, strata, pixel_key ^ 0x9e3779b9u, rng, ls.u, ls.v);
    ls.pick = rng.uniform();
    e += ctx.lights.irradiance(sp.p, sp.ns, sp.ng, ls, stats.rays, sky);
  }
  e *= 1.0f / float(light_samples);
  if (s.bounces > 0) {
    if (s.gi == GiMode::ic) e += cached_indirect(frame, sp, 0, stats);
    else if (s.gi == GiMode::path) e += path_indirect_irradiance(ctx, sp, s.bounces, rng, stats.rays);
  }
  return radiance + sp.albedo * e * (1.0f / kPi);
}

// Overture: only what the cache needs at a camera hit, nothing on film.
void prime_cache_at(const FrameContext& frame, int px, int py, ThreadStats& stats) {
  const ShadingContext& ctx = frame.shading;
  const Vec3 dir = ctx.camera.direction(float(px) + 0.5f, float(py) + 0.5f);
  Hit hit;
  if (!ctx.accel.intersect(ctx.camera.eye(), dir, 1e30f, hit, RayKind::primary, stats.rays)) return;
  const SurfacePoint sp = make_surface(ctx.scene, hit, dir);
  if (max_component(sp.albedo) > 0) cached_indirect(frame, sp, 0, stats);
}

}  // namespace

Vec3 cached_indirect(const FrameContext& frame, const SurfacePoint& sp, uint32_t level, ThreadStats& stats) {
  Vec3 e;
  const bool timed = (stats.lookups & 15) == 0;  // time 1 lookup in 16: clock reads cost more than a hit
  const auto start = timed ? Clock::now() : Clock::time_point();
  ++stats.lookups;
  const bool found = frame.cache->lookup(sp.p, sp.ns, level, e);
  if (timed) stats.interpolate_seconds += 16 * std::chrono::duration<double>(Clock::now() - start).count();
  if (found) {
    ++stats.interpolated;
    return e;
  }
  const auto record_start = Clock::now();
  Record record = evaluate_irradiance(frame, sp, level);
  record.level = level;
  cache_insert(frame, record);
  ++stats.records_created;  // still this thread: the evaluation ran isolated
  stats.record_seconds += std::chrono::duration<double>(Clock::now() - record_start).count();
  return record.irradiance;
}

void trace_tile(const FrameContext& frame, const Tile& tile) {
  ThreadStats& stats = frame.stats->local();
  if (!frame.film) {
    for (int y = tile.y0; y < tile.y1; y += frame.stride)
      for (int x = tile.x0; x < tile.x1; x += frame.stride) prime_cache_at(frame, x, y, stats);
    return;
  }
  const RenderSettings& s = frame.shading.settings;
  const int spp = s.gi == GiMode::path ? s.path_spp : s.spp;
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) {
      Vec3 sum(0);
      for (int i = 0; i < spp; ++i) sum += shade_camera_sample(frame, x, y, i, stats);
      frame.film->at(x, y) = sum * (1.0f / float(spp));
    }
}

}  // namespace icr
