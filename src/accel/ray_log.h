/*
 * ray_log.h: the exact ray population of a render (--record-rays FILE), for perf/raylimit,
 * which replays it through Embree alone to measure how close the render runs to the
 * ray-casting limit of the same rays.
 *
 * Each thread appends to a log of its own (no synchronisation on the ray path); the logs are
 * written one after another, each in the order its thread cast its rays, so coherent runs
 * (a record's hemisphere, a tile's camera rays) stay together in the file.
 *
 * File (little-endian): magic "ICRRAYS1", ray count (u64), then per ray 32 bytes: origin and
 * direction (6 floats), tfar (float), kind (u8: RayKind), query (u8: 0 intersect, 1 occluded)
 * and two bytes of padding.
 */
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/math.h"

namespace icr {

struct LoggedRay {
  float org[3], dir[3], tfar;
  uint8_t kind, query, pad[2];
};
static_assert(sizeof(LoggedRay) == 32);

class RayLog {
 public:
  void add(Vec3 o, Vec3 d, float tfar, int kind, bool occluded) {
    rays_.local().push_back({{o.x, o.y, o.z}, {d.x, d.y, d.z}, tfar, uint8_t(kind), uint8_t(occluded ? 1 : 0), {0, 0}});
  }
  size_t size() const;
  // Writes the log atomically; throws InputError naming the path on failure.
  void write(const std::filesystem::path& path) const;
  // Reads a log written by write(); throws InputError naming the path.
  static std::vector<LoggedRay> read(const std::filesystem::path& path);

 private:
  tbb::enumerable_thread_specific<std::vector<LoggedRay>> rays_;
};

}  // namespace icr
