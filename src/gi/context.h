/*
 * context.h: what the light-transport code reads while rendering: the scene, its Embree
 * acceleration structure, the lights, the camera and the render settings. Read-only, shared
 * by all threads.
 */
#pragma once
#include "accel/accel.h"
#include "light/lights.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace icr {

struct ShadingContext {
  const Scene& scene;
  const Accel& accel;
  const Lights& lights;
  const Camera& camera;
  const RenderSettings& settings;
};

// Per-thread counters, summed into --stats at the end of a frame.
struct ThreadStats {
  RayCounts rays;
  uint64_t lookups = 0;
  uint64_t interpolated = 0;
  uint64_t candidate_gathers = 0;  // tiles' candidate sets gathered (tasks/cached_indirect.h)
  uint64_t candidate_lookups = 0;  // lookups answered from such a set instead of an octree walk
  uint64_t pixel_reuses = 0;       // camera samples that took their pixel's last answer (pixel_irradiance.h)
  uint64_t records_created = 0;
  uint64_t camera_samples = 0;     // taken by the final pass's pixels (adaptive sampling takes fewer)
  double record_seconds = 0;
  double interpolate_seconds = 0;  // estimated from a timed 1-in-16 sample of lookups (preempted ones left out)
  ThreadStats& operator+=(const ThreadStats& o) {
    rays += o.rays;
    lookups += o.lookups;
    interpolated += o.interpolated;
    candidate_gathers += o.candidate_gathers;
    candidate_lookups += o.candidate_lookups;
    pixel_reuses += o.pixel_reuses;
    records_created += o.records_created;
    camera_samples += o.camera_samples;
    record_seconds += o.record_seconds;
    interpolate_seconds += o.interpolate_seconds;
    return *this;
  }
};

}  // namespace icr
