/*
 * deterministic_pass.cpp: see deterministic_pass.h.
 */
#include "tasks/deterministic_pass.h"

#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "tasks/tile_trace.h"

namespace icr {

namespace {

// Tile `index` with its own records, which go to records_by_tile[index] (each task writes only
// its own tile's list).
void trace_tile_alone(const PassContext& pass, const std::vector<Tile>& tiles, size_t index,
                      RecordsByTile& records_by_tile) {
  TileRecords own;
  PassContext tile_pass = pass;
  tile_pass.tile_records = &own;
  trace_tile(tile_pass, tiles[index]);
  records_by_tile[index] = own.take();
  if (pass.progress) pass.progress->advance();
}

}  // namespace

RecordsByTile run_deterministic_pass(const PassContext& pass, const std::vector<Tile>& tiles,
                                     const std::vector<size_t>& which) {
  RecordsByTile records_by_tile(tiles.size());
  if (pass.progress) pass.progress->start(which.size());
  // One task per tile, as in run_pass: tiles differ wildly in cost.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 1),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t k = range.begin(); k != range.end(); ++k)
                        trace_tile_alone(pass, tiles, which[k], records_by_tile);
                    },
                    tbb::simple_partitioner());
  if (pass.progress) pass.progress->finish();
  return records_by_tile;
}

RecordsByTile run_claimed_pass(const PassContext& shared_pass, const std::vector<Tile>& tiles, const NextTile& next_tile) {
  RecordsByTile records_by_tile(tiles.size());
  PassContext pass = shared_pass;
  pass.progress = nullptr;  // how many tiles this process gets is known only at the end
  // A pipeline: its serial stage claims tiles one at a time (one claim in flight, as the
  // claimer requires), its parallel stage traces them; two tiles in flight per thread keep
  // every thread busy while a claim waits for its answer.
  const size_t in_flight = 2 * size_t(tbb::this_task_arena::max_concurrency());
  tbb::parallel_pipeline(
      in_flight,
      tbb::make_filter<void, size_t>(tbb::filter_mode::serial_in_order,
                                     [&](tbb::flow_control& control) {
                                       size_t index = 0;
                                       if (!next_tile(index)) control.stop();
                                       return index;
                                     }) &
          tbb::make_filter<size_t, void>(tbb::filter_mode::parallel, [&](size_t index) {
            trace_tile_alone(pass, tiles, index, records_by_tile);
          }));
  return records_by_tile;
}

std::vector<size_t> all_tiles(size_t count) {
  std::vector<size_t> indices(count);
  std::iota(indices.begin(), indices.end(), size_t(0));
  return indices;
}

}  // namespace icr
