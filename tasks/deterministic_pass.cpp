/*
 * deterministic_pass.cpp: see deterministic_pass.h.
 */
#include "tasks/deterministic_pass.h"

#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "tasks/tile_trace.h"

namespace icr {

RecordsByTile run_deterministic_pass(const PassContext& pass, const std::vector<Tile>& tiles,
                                     const std::vector<size_t>& which) {
  RecordsByTile records_by_tile(tiles.size());
  if (pass.progress) pass.progress->start(which.size());
  // One task per tile, as in run_pass: tiles differ wildly in cost.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 1),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t k = range.begin(); k != range.end(); ++k) {
                        const size_t index = which[k];
                        TileRecords own;
                        PassContext tile_pass = pass;
                        tile_pass.tile_records = &own;
                        trace_tile(tile_pass, tiles[index]);
                        records_by_tile[index] = own.take();  // each task writes only its tile's list
                        if (pass.progress) pass.progress->advance();
                      }
                    },
                    tbb::simple_partitioner());
  if (pass.progress) pass.progress->finish();
  return records_by_tile;
}

std::vector<size_t> all_tiles(size_t count) {
  std::vector<size_t> indices(count);
  std::iota(indices.begin(), indices.end(), size_t(0));
  return indices;
}

}  // namespace icr
