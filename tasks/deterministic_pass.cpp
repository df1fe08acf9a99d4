/*
 * deterministic_pass.cpp: see deterministic_pass.h.
 */
#include "tasks/deterministic_pass.h"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "tasks/tile_loop.h"

namespace icr {

RecordsByTile run_deterministic_pass(const PassContext& pass, const std::vector<Tile>& tiles,
                                     const std::vector<size_t>& which) {
  RecordsByTile records_by_tile(tiles.size());
  run_tiles(pass, tiles, which, &records_by_tile);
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
            run_tile(pass, tiles, index, &records_by_tile);
          }));
  return records_by_tile;
}

}  // namespace icr
