/*
 * tile_trace.cpp: see tile_trace.h.
 */
#include "tasks/tile_trace.h"

#include <vector>

#include "core/rng.h"
#include "core/sampling.h"
#include "film/pixel_estimate.h"
#include "gi/path_tracer.h"
#include "gi/camera_path.h"
#include "tasks/cached_indirect.h"

namespace icr {
namespace {

// A 2D sample for stratum i of n: jittered in an n-strata grid when n is a perfect square, else
// (and with adaptive sampling, where any prefix must be even) point i of the progressive sequence.
void sample_2d(int i, int n, uint32_t scramble, Rng& rng, bool progressive, float& u, float& v) {
  if (!progressive) {
    const int side = int(std::lround(std::sqrt(double(n))));
    if (side > 1 && side * side == n) {
      int sx, sy;
      stratum_2d(i, side, scramble, sx, sy);
      u = (float(sx) + rng.uniform()) / float(side);
      v = (float(sy) + rng.uniform()) / float(side);
      return;
    }
  }
  progressive_2d(uint32_t(i), scramble, u, v);
}

// The emitter choice of light sample i in a pixel, spread over [0, 1) as sample_2d spreads
// the point on the emitter: a random choice leaves a pixel's few samples unevenly spread over
// lights of similar share (the Conference room's six). The same progressive sequence with fixed
// sampling too: stratified_1d's strata, visited in the order of i, would give each emitter the
// samples of a band of stratum_2d's rows, so that a pixel sampled only part of each emitter
// however many samples it took.
float pick_1d(int i, uint32_t scramble) { return progressive_1d(uint32_t(i), scramble); }

// What a camera sample's lookups may answer from under the settings' LookupMode: the tile's
// candidate sets and the pixel's last answers (cached_indirect.h).
CameraLookups camera_lookups(const RenderSettings& s, NearbySets& nearby, PixelAnswers& pixel) {
  if (s.lookups == LookupMode::walk) return {};
  return {&nearby, s.lookups == LookupMode::pixel ? &pixel : nullptr};
}

// A camera sample up to its camera ray: the sample's random stream after the jitter's draws, so
// that shading draws what it drew when each ray was cast as it was made, and its pixel's keys.
struct CameraSample {
  uint32_t slot;      // the pixel's index in the tile's arrays
  int sample;
  uint32_t pixel_key; // the pixel's index in the image
  uint32_t scramble;  // of every sequence of the pixel (jitter, light point, light choice, first bounce)
  Rng rng;
};

uint32_t pixel_key_of(const Camera& camera, int px, int py) { return uint32_t(py) * uint32_t(camera.width()) + uint32_t(px); }

// Sample `sample` of pixel (px, py) and its camera ray, into `ray`.
CameraSample begin_camera_sample(const ShadingContext& ctx, uint32_t slot, int px, int py, int sample, RayQuery& ray) {
  const RenderSettings& s = ctx.settings;
  const uint32_t pixel_key = pixel_key_of(ctx.camera, px, py);
  // The sequences are scrambled by the seed too: the progressive ones draw nothing from rng, so
  // the seed is what makes them differ from one --seed to another.
  CameraSample cs{slot, sample, pixel_key, hash_combine(pixel_key, s.seed),
                  Rng(pixel_key, uint32_t(sample), 0xca3e + s.seed * 0x9e3779b9u)};
  float jx, jy;
  sample_2d(sample, s.samples_per_pixel(), cs.scramble, cs.rng, s.noise_threshold > 0, jx, jy);
  ray = RayQuery{ctx.camera.eye(), ctx.camera.direction(float(px) + jx, float(py) + jy), 1e30f, false, Hit{}};
  return cs;
}

Vec3 shade_camera_sample(const PassContext& pass, CameraSample& cs, const RayQuery& ray, CameraLookups lookups,
                         ThreadStats& stats) {
  const ShadingContext& ctx = pass.shading;
  const RenderSettings& s = ctx.settings;
  const uint32_t scramble = cs.scramble;
  const int sample = cs.sample, spp = s.samples_per_pixel();
  const bool progressive = s.noise_threshold > 0;
  Rng& rng = cs.rng;
  const int light_samples = s.light_samples;
  const int strata = spp * light_samples;
  const bool indirect_follows = s.bounces > 0 && s.gi != GiMode::none;
  const Lights::Sky sky = indirect_follows ? Lights::Sky::via_hemisphere : Lights::Sky::sampled;
  // E at each diffuse vertex of the camera path (camera_path.h).
  const auto diffuse_irradiance = [&](const SurfacePoint& sp, float chain_length) {
    Vec3 e(0);
    for (int l = 0; l < light_samples; ++l) {
      LightSample ls{};
      sample_2d(sample * light_samples + l, strata, scramble ^ 0x9e3779b9u, rng, progressive, ls.u, ls.v);
      ls.pick = pick_1d(sample * light_samples + l, scramble ^ 0x85ebca6bu);
      e += ctx.lights.irradiance(sp.p, sp.ns, sp.ng, ls, stats.rays, sky);
    }
    e *= 1.0f / float(light_samples);
    if (s.bounces > 0) {
      if (s.gi == GiMode::ic) e += cached_indirect(pass, sp, 0, stats, chain_length, &lookups);
      else if (s.gi == GiMode::path) {
        // The first bounce's direction spread over the pixel's samples like its jitter.
        UnitSquareSample first{};
        sample_2d(sample, spp, scramble ^ 0x3c6ef372u, rng, progressive, first.u, first.v);
        e += path_indirect_irradiance(ctx, sp, s.bounces, first, rng, stats.rays);
      }
    }
    return e;
  };
  const uint32_t events_key = hash_combine(hash_combine(cs.pixel_key, uint32_t(sample)), s.seed);
  return camera_path_radiance(ctx, ray, diffuse_irradiance, events_key, stats.rays);
}

// What a tile's camera samples share: each pixel's estimate and last answers, the tile's
// candidate sets, and the stream their camera rays are cast in. Samples are cast as Embree
// streams of up to kRun neighbouring camera rays, then shaded in the order they were taken: the
// order of casting one ray at a time, so the cache takes the same lookups and records.
class TileSampler {
 public:
  TileSampler(const PassContext& pass, const Tile& tile, ThreadStats& stats)
      : pass_(pass), tile_(tile), stats_(stats), width_(tile.x1 - tile.x0),
        estimates_(size_t(width_) * size_t(tile.y1 - tile.y0)), pixels_(estimates_.size()) {
    samples_.reserve(kRun);
    rays_.reserve(kRun);
  }

  // Pixel (i, j) of the tile, row-major.
  uint32_t slot(int i, int j) const { return uint32_t(j * width_ + i); }
  const PixelEstimate& estimate(size_t slot) const { return estimates_[slot]; }

  // Samples [from, to) of the tile's pixel (i, j): in its estimate once flush() has returned.
  void take(int i, int j, int from, int to) {
    for (int n = from; n < to; ++n) {
      samples_.push_back(begin_camera_sample(pass_.shading, slot(i, j), tile_.x0 + i, tile_.y0 + j, n, rays_.emplace_back()));
      if (samples_.size() == kRun) flush();
    }
  }

  void flush() {
    pass_.shading.accel.intersect_coherent(rays_, RayKind::primary, stats_.rays);
    const RenderSettings& s = pass_.shading.settings;
    for (size_t k = 0; k < samples_.size(); ++k) {
      CameraSample& cs = samples_[k];
      estimates_[cs.slot].add(shade_camera_sample(pass_, cs, rays_[k], camera_lookups(s, nearby_, pixels_[cs.slot]), stats_));
    }
    samples_.clear();
    rays_.clear();
  }

  // Every pixel's mean to the film, and its count of samples to the statistics.
  void write_film() {
    for (int j = 0; j < tile_.y1 - tile_.y0; ++j)
      for (int i = 0; i < width_; ++i) {
        const PixelEstimate& e = estimates_[slot(i, j)];
        pass_.film->at(tile_.x0 + i, tile_.y0 + j) = e.mean();
        record_samples_taken(tile_.x0 + i, tile_.y0 + j, e.count());
      }
  }

 private:
  void record_samples_taken(int x, int y, int count) {
    stats_.camera_samples += uint64_t(count);
    if (pass_.samples_taken)
      (*pass_.samples_taken)[size_t(y) * size_t(pass_.shading.camera.width()) + size_t(x)] = uint32_t(count);
  }

  static constexpr size_t kRun = 256;
  const PassContext& pass_;
  const Tile& tile_;
  ThreadStats& stats_;
  const int width_;
  std::vector<PixelEstimate> estimates_;
  std::vector<PixelAnswers> pixels_;  // kept from round to round
  NearbySets nearby_;                 // free mode: records other threads add meanwhile join a set at its next gather
  std::vector<CameraSample> samples_;
  std::vector<RayQuery> rays_;        // samples_[k]'s camera ray
};

// Overture: only what the cache needs at the diffuse vertices of a pixel-centre camera path
// (its first hit, and through mirrors, glass and glossy lobes the hits beyond: sample 0's
// chain), nothing on film. Without the vertices beyond, every record behind a specular surface
// would be made in the final pass, where a deterministic pass's tiles cannot share them.
void prime_cache_at(const PassContext& pass, int px, int py, ThreadStats& stats) {
  const ShadingContext& ctx = pass.shading;
  const Vec3 dir = ctx.camera.direction(float(px) + 0.5f, float(py) + 0.5f);
  const auto prime = [&](const SurfacePoint& sp, float chain_length) {
    cached_indirect(pass, sp, 0, stats, chain_length);
    return Vec3(0);
  };
  const uint32_t events_key = hash_combine(hash_combine(pixel_key_of(ctx.camera, px, py), 0u), ctx.settings.seed);
  camera_path_radiance(ctx, ctx.camera.eye(), dir, prime, events_key, stats.rays);
}

// Every pixel of the tile gets samples_per_pixel() camera samples.
void trace_fixed(const PassContext& pass, const Tile& tile, ThreadStats& stats) {
  TileSampler tile_samples(pass, tile, stats);
  const int spp = pass.shading.settings.samples_per_pixel();
  for (int j = 0; j < tile.y1 - tile.y0; ++j)
    for (int i = 0; i < tile.x1 - tile.x0; ++i) tile_samples.take(i, j, 0, spp);
  tile_samples.flush();
  tile_samples.write_film();
}

// Adaptive sampling (noise_threshold > 0): the tile's pixels take samples in rounds, the
// first of adaptive_min_samples(), then adaptive_batch() more each; after a round a pixel goes
// on while it or one of its neighbours in the tile has not converged. The neighbours matter: a
// pixel whose first samples all missed a small bright feature (the edge of a light) looks
// converged, with zero variance, and would keep that bias; a neighbour that saw the feature
// has not converged and keeps it sampling.
void trace_adaptive(const PassContext& pass, const Tile& tile, ThreadStats& stats) {
  const RenderSettings& s = pass.shading.settings;
  const int spp = s.samples_per_pixel();
  const int w = tile.x1 - tile.x0, h = tile.y1 - tile.y0;
  TileSampler tile_samples(pass, tile, stats);
  std::vector<uint8_t> active(size_t(w) * size_t(h), 1), converged(active.size(), 0);
  for (int target = adaptive_min_samples(spp); ; target = std::min(spp, target + adaptive_batch(spp))) {
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const uint32_t slot = tile_samples.slot(i, j);
        if (active[slot]) tile_samples.take(i, j, tile_samples.estimate(slot).count(), target);
      }
    tile_samples.flush();
    for (size_t k = 0; k < active.size(); ++k)
      if (active[k]) converged[k] = tile_samples.estimate(k).converged(s.noise_threshold);
    if (target == spp) break;
    bool any_active = false;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        bool settled = true;
        for (int dj = -1; dj <= 1 && settled; ++dj)
          for (int di = -1; di <= 1 && settled; ++di) {
            const int ni = i + di, nj = j + dj;
            if (ni >= 0 && ni < w && nj >= 0 && nj < h) settled = converged[size_t(nj) * size_t(w) + size_t(ni)];
          }
        active[size_t(j) * size_t(w) + size_t(i)] = !settled;
        any_active |= !settled;
      }
    if (!any_active) break;
  }
  tile_samples.write_film();
}

}  // namespace

void trace_tile(const PassContext& pass, const Tile& tile) {
  ThreadStats& stats = pass.stats->local();
  if (!pass.film) {
    for (int y = tile.y0; y < tile.y1; y += pass.stride)
      for (int x = tile.x0; x < tile.x1; x += pass.stride) prime_cache_at(pass, x, y, stats);
    return;
  }
  if (pass.shading.settings.noise_threshold > 0) trace_adaptive(pass, tile, stats);
  else trace_fixed(pass, tile, stats);
}

}  // namespace icr
