/*
 * cached_indirect.cpp: see cached_indirect.h.
 */
#include "tasks/cached_indirect.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/clock.h"
#include "tasks/cache_insert.h"
#include "tasks/irradiance_evaluate.h"

namespace icr {
namespace {

// A timed lookup longer than this was preempted (a lookup takes 0.1-1 us): not counted.
constexpr double kPreemptedLookupSeconds = 20e-6;

// What a timed interval costs beyond the work inside it (the tail of one clock read and the
// head of the next, a sizeable part of a lookup on a virtual clock): the smallest of many
// back-to-back intervals, taken once and subtracted from each timed lookup.
double clock_overhead_seconds() {
  static const double overhead = [] {
    double least = 1.0;
    for (int i = 0; i < 256; ++i) {
      const auto a = Clock::now();
      const auto b = Clock::now();
      least = std::min(least, std::chrono::duration<double>(b - a).count());
    }
    return least;
  }();
  return overhead;
}

// The lookup: the shared cache alone, or in a deterministic pass the shared cache (read-only)
// and then the tile's own records, summed as one cache.
// A deterministic pass's lookup ends here: the shared cache's sum so far plus the tile's records.
bool with_tile_records(const PassContext& pass, const SurfacePoint& sp, uint32_t level, IrradianceSum& sum, Vec3& e) {
  pass.tile_records->accumulate(sp.p, sp.ns, level, pass.cache->global().accuracy(), sum);
  if (!sum.found()) return false;
  e = sum.estimate();
  return true;
}

bool lookup(const PassContext& pass, const SurfacePoint& sp, uint32_t level, Vec3& e) {
  if (!pass.tile_records) return pass.cache->lookup(sp.p, sp.ns, level, e);
  IrradianceSum sum;
  pass.cache->accumulate(sp.p, sp.ns, level, sum);
  return with_tile_records(pass, sp, level, sum, e);
}

// A pixel's footprint on the surface at sp: a surface seen at a grazing angle stretches the
// pixel along it by 1 / cos (counted up to 2x: a larger ball answers more samples but gives
// every lookup more candidates).
float surface_footprint(const PassContext& pass, const SurfacePoint& sp, float chain_length) {
  const Camera& camera = pass.shading.camera;
  float pixel = camera.pixel_footprint(sp.p);
  if (chain_length > 0) pixel = std::max(pixel, camera.pixel_footprint_at(chain_length));
  const float facing = chain_length > 0 ? 1.0f : std::fabs(dot(normalize(sp.p - camera.eye()), sp.ng));
  return pixel / std::max(facing, 0.5f);
}

// The same lookup answered from one of the tile's candidate sets, the least recent gathered
// afresh around the point where none covers it, or from a walk where NearbySets says a set would
// serve no other lookup (then `anchor` stays null); `anchor`: see CandidateSet::interpolate.
bool lookup_nearby(const PassContext& pass, const SurfacePoint& sp, uint32_t level, float chain_length,
                   NearbySets& sets, ThreadStats& stats, Vec3& e, const Record** anchor) {
  const bool through_events = chain_length > 0;
  CandidateSet* covering = sets.covering(sp.p, level, through_events);
  if (!covering && !sets.worth_gathering(through_events)) return lookup(pass, sp, level, e);  // no anchor
  if (!covering) {
    covering = &sets.least_recent();
    pass.cache->gather(sp.p, kCandidateReachPixels * surface_footprint(pass, sp, chain_length), level, *covering);
    ++stats.candidate_gathers;
  }
  const CandidateSet& nearby = *covering;
  ++stats.candidate_lookups;
  if (!pass.tile_records) return nearby.interpolate(sp.p, sp.ns, e, anchor);
  IrradianceSum sum;
  nearby.accumulate(sp.p, sp.ns, sum, anchor);
  return with_tile_records(pass, sp, level, sum, e);
}

// A camera sample's lookup: its pixel's last answer where that serves (pixel_irradiance.h),
// else the candidate set's, which the pixel then remembers.
bool lookup_for_pixel(const PassContext& pass, const SurfacePoint& sp, float chain_length, CameraLookups& camera,
                      ThreadStats& stats, Vec3& e) {
  PixelIrradiance* pixel = camera.pixel ? &camera.pixel->for_chain(chain_length) : nullptr;
  if (pixel && pixel->answers(sp.p, sp.ns, pass.cache->global().accuracy(), e)) {
    ++stats.pixel_reuses;
    return true;
  }
  const Record* anchor = nullptr;
  const bool found = lookup_nearby(pass, sp, 0, chain_length, *camera.nearby, stats, e, &anchor);
  if (found && pixel) pixel->remember(sp.p, surface_footprint(pass, sp, chain_length), e, anchor);
  return found;
}

}  // namespace

Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats,
                     float chain_length, CameraLookups* camera) {
  Vec3 e;
  const bool timed = (stats.lookups & 15) == 0;  // time 1 lookup in 16: clock reads cost more than a hit
  const auto start = timed ? Clock::now() : Clock::time_point();
  ++stats.lookups;
  const bool found = camera && camera->nearby ? lookup_for_pixel(pass, sp, chain_length, *camera, stats, e)
                                             : lookup(pass, sp, level, e);
  if (timed) {
    const double seconds = seconds_since(start) - clock_overhead_seconds();
    // A lookup takes 0.1-1 us. One timed across a preemption (milliseconds) would count the
    // preemption 16 times over and make the share vary from run to run; it is left out, as the
    // time is not the lookup's.
    if (seconds < kPreemptedLookupSeconds) stats.interpolate_seconds += 16 * std::max(0.0, seconds);
  }
  if (found) {
    ++stats.interpolated;
    return e;
  }
  if (!pass.new_records) return Vec3(0);  // a preview: only what the cache already holds
  const auto record_start = Clock::now();
  // Deeper bounces: a record's hemisphere hits take their own indirect light from the cache.
  const DeeperIndirect deeper = [&pass](const SurfacePoint& hit, uint32_t deeper_level) {
    return cached_indirect(pass, hit, deeper_level, pass.stats->local());
  };
  const bool deeper_bounces = int(level) + 1 < pass.shading.settings.bounces;
  Record record = evaluate_irradiance(pass, sp, level, deeper_bounces ? &deeper : nullptr);
  record.level = level;
  cache_insert(pass, record, chain_length);
  // The new record lies where the pixel's next samples look. (A deterministic pass keeps it
  // with the tile's records, which every lookup reads anyway.)
  if (camera && camera->nearby && !pass.tile_records) camera->nearby->invalidate();
  ++stats.records_created;  // still this thread: the evaluation ran isolated
  stats.record_seconds += seconds_since(record_start);
  return record.irradiance;
}

}  // namespace icr
