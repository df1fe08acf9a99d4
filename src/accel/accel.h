/*
 * accel.h: the Embree device and scene, built once from the Scene's triangle soup.
 * intersect() wraps rtcIntersect1, occluded() wraps rtcOccluded1, and intersect_coherent()
 * casts a run of neighbouring rays (a tile's camera rays) as one rtcIntersect1M stream with
 * Embree's coherent traversal, which pays for camera rays (and not for shadow and hemisphere
 * rays: perf/raylimit). Rays with a non-finite
 * or zero direction are never handed to Embree (Debian's Embree asserts on them). Materials
 * with cut-outs (MTL d < 1, map_d) are seen through by every ray kind alike, through Embree's
 * intersection and occlusion filter functions, installed only when the scene has some.
 */
#pragma once
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "accel/ray_log.h"
#include "core/math.h"
#include "scene/scene.h"

namespace icr {

enum class RayKind { primary, shadow, hemisphere, path, count };

// Rays traced by one thread, by kind; summed over threads for --stats.
struct RayCounts {
  uint64_t by_kind[int(RayKind::count)] = {};
  void add(RayKind k) { ++by_kind[int(k)]; }
  RayCounts& operator+=(const RayCounts& o) {
    for (int i = 0; i < int(RayKind::count); ++i) by_kind[i] += o.by_kind[i];
    return *this;
  }
};

struct Hit {
  float t = 0;
  uint32_t tri = 0;
  float b1 = 0, b2 = 0;  // barycentrics of corners 1 and 2
  Vec3 position;         // from barycentrics: more accurate than origin + t * dir
  Vec3 geometric_normal; // unit, counter-clockwise winding
};

// One ray of a stream and what it found (`hit` holds only where `found`).
struct RayQuery {
  Vec3 origin, dir;
  float tfar = 1e30f;
  bool found = false;
  Hit hit;
};

class Accel {
 public:
  explicit Accel(const Scene& scene);
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  bool intersect(Vec3 origin, Vec3 dir, float tfar, Hit& hit, RayKind kind, RayCounts& counts) const;
  bool occluded(Vec3 origin, Vec3 dir, float tfar, RayKind kind, RayCounts& counts) const;
  // The closest hit of every query, as intersect() finds it one at a time; the queries should be
  // coherent (similar origins and directions), or the stream is slower than single rays.
  void intersect_coherent(std::span<RayQuery> queries, RayKind kind, RayCounts& counts) const;
  // A ray origin just off the surface on the side that `dir` leaves towards.
  Vec3 offset_origin(Vec3 p, Vec3 geometric_normal, Vec3 dir) const;
  // True if anything blocks the segment from `p` (offset off its surface) to the point `q` on
  // another surface; the segment stops an offset short of q so q's own surface never counts.
  bool segment_occluded(Vec3 p, Vec3 geometric_normal, Vec3 q, RayKind kind, RayCounts& counts) const;

  // While set, every ray handed to Embree is also appended to `log` (--record-rays).
  void set_ray_log(RayLog* log) { ray_log_ = log; }
  // The Embree scene, for tools that cast rays themselves (perf/raylimit).
  RTCScene embree_scene() const { return rtc_scene_; }

 private:
  // Embree reports errors through a callback inside its own frames, where throwing is not
  // allowed: the callback records the first message and build steps throw after the call.
  struct ErrorLog {
    std::mutex mutex;
    std::string first;
  };
  static void record_error(void* log, RTCError code, const char* message);
  bool accept(const Vec3& origin, const Vec3& dir, float tfar, RayKind kind, bool occlusion, RayCounts& counts) const;
  void complete_hit(const RTCRayHit& rh, Hit& hit) const;
  void throw_if_failed(const char* step);
  [[noreturn]] void fail_building(RTCGeometry geometry, const char* step);

  ErrorLog errors_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_scene_ = nullptr;
  float offset_scale_ = 1e-4f;
  RayLog* ray_log_ = nullptr;
  // Each triangle's three corner positions side by side (the Scene's, copied): a hit reads one
  // place, where through the Scene's indices it read four (index, then three vertices).
  std::vector<Vec3> corners_;
};

}  // namespace icr
