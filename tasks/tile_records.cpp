/*
 * tile_records.cpp: see tile_records.h.
 */
#include "tasks/tile_records.h"

namespace icr {

void TileRecords::accumulate(Vec3 x, Vec3 n, uint32_t level, float accuracy, IrradianceSum& sum) const {
  for (const Record& r : records_) {
    if (r.level != level || beyond_reach(x, r.position, r.radius, accuracy)) continue;
    add_valid_record(x, n, r.position, r.normal, r.radius, accuracy, r.irradiance, r.rot_grad, r.trans_grad, sum);
  }
}

size_t publish_records(IrradianceCache& cache, const RecordsByTile& records_by_tile, const RadiusFloor* clamp_floor) {
  size_t published = 0;
  for (const auto& tile_records : records_by_tile)
    for (const Record& r : tile_records) {
      if (clamp_floor) {
        Record clamped = r;
        cache.publish_clamped(clamped, *clamp_floor);
      } else {
        cache.publish(r);
      }
      ++published;
    }
  return published;
}

}  // namespace icr
