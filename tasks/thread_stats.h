/*
 * thread_stats.h: the counters each thread of a pass keeps (one ThreadStats per thread, in
 * PassContext::stats), summed into --stats at the end of a frame (render/stats.cpp).
 */
#pragma once
#include <cstdint>

#include "accel/accel.h"

namespace icr {

// The per-thread counters, each declared once: X(type, name, --stats key as a JSON pointer, what
// it counts). The declaration gives the field of ThreadStats (each thread's slot), the sum over
// threads and the key render/stats.cpp writes it at.
#define ICR_THREAD_COUNTERS(X)                                                                   \
  X(uint64_t, lookups, "/cache/lookups", "cache lookups by camera samples and paths")           \
  X(uint64_t, interpolated, "/cache/interpolated", "lookups answered by interpolation")         \
  X(uint64_t, candidate_gathers, "/cache/candidate_gathers",                                     \
    "tiles' candidate sets gathered (tasks/cached_indirect.h)")                                  \
  X(uint64_t, candidate_lookups, "/cache/candidate_lookups",                                     \
    "lookups answered from such a set instead of an octree walk")                                \
  X(uint64_t, pixel_reuses, "/cache/pixel_reuses",                                               \
    "camera samples that took their pixel's last answer (pixel_irradiance.h)")                   \
  X(uint64_t, records_created, "/cache/records_created", "records computed")                     \
  X(uint64_t, camera_samples, "/image/camera_samples",                                           \
    "taken by the final pass's pixels (adaptive sampling takes fewer)")                          \
  X(double, record_seconds, "/cache/record_s", "computing records")                              \
  X(double, interpolate_seconds, "/cache/interpolate_s",                                         \
    "estimated from a timed 1-in-16 sample of lookups (preempted ones left out)")

// One thread's counters (and its rays by kind), summed into --stats at the end of a frame.
struct ThreadStats {
  RayCounts rays;
#define ICR_COUNTER_FIELD(type, name, key, what) type name = 0;
  ICR_THREAD_COUNTERS(ICR_COUNTER_FIELD)
#undef ICR_COUNTER_FIELD

  ThreadStats& operator+=(const ThreadStats& o) {
    rays += o.rays;
#define ICR_COUNTER_SUM(type, name, key, what) name += o.name;
    ICR_THREAD_COUNTERS(ICR_COUNTER_SUM)
#undef ICR_COUNTER_SUM
    return *this;
  }
  // Calls f(key, value) for every counter.
  template <class F>
  void for_each_counter(F&& f) const {
#define ICR_COUNTER_VISIT(type, name, key, what) f(key, name);
    ICR_THREAD_COUNTERS(ICR_COUNTER_VISIT)
#undef ICR_COUNTER_VISIT
  }
};

}  // namespace icr
