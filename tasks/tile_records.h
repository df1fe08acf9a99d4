/*
 * tile_records.h: the records of a deterministic pass (tasks/deterministic_pass.h), kept per
 * tile until the pass ends, and their publication into the shared cache.
 *  - TileRecords: one tile's own records of the current pass, in creation order. Its lookups
 *    use the shared weights (cache/weights.h) and add to the same IrradianceSum as the shared
 *    cache's lookup, so a tile sees the earlier passes' records and its own as one cache.
 *    A tile makes tens of records in a pass: a linear scan is cheaper than any index.
 *  - RecordsByTile: a pass's records, indexed by tile index (an empty list for tiles this
 *    process did not render).
 *  - publish_records: the one place where a pass's records enter the shared cache: in tile
 *    order, then creation order, from one thread. The octree's layout, and with it the order
 *    of every later lookup's sum, is then the same for any thread count and variant. (A
 *    distributed render gathers every rank's RecordsByTile before calling it.)
 */
#pragma once
#include <vector>

#include "cache/cache.h"
#include "cache/record.h"

namespace icr {

class TileRecords {
 public:
  // The record as stored (radius clamped, gradients final).
  void add(const Record& record) { records_.push_back(record); }
  // Adds the valid records of bounce level `level` at (x, n), in creation order.
  void accumulate(Vec3 x, Vec3 n, uint32_t level, float accuracy, IrradianceSum& sum) const;
  // The tile's records, leaving the store empty.
  std::vector<Record> take() { return std::move(records_); }
  size_t size() const { return records_.size(); }

 private:
  std::vector<Record> records_;
};

using RecordsByTile = std::vector<std::vector<Record>>;

// Publishes every record of `records_by_tile` into `cache`, tile 0 first, each tile's in
// creation order; with a floor, after neighbour clamping (neighbour_clamp.h: in that order, so
// deterministic). Call with no lookup in flight. Returns how many it published.
size_t publish_records(IrradianceCache& cache, const RecordsByTile& records_by_tile,
                       const RadiusFloor* clamp_floor = nullptr);

}  // namespace icr
