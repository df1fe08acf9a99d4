/*
 * task_graph.cpp: see task_graph.h.
 */
#include "tasks/task_graph.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/progress.h"
#include "tasks/tile_trace.h"

namespace icr {

std::vector<Tile> make_tiles(int width, int height, int tile_size) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += tile_size)
    for (int x = 0; x < width; x += tile_size)
      tiles.push_back({x, y, std::min(width, x + tile_size), std::min(height, y + tile_size)});
  return tiles;
}

void run_pass(const PassContext& pass) {
  const auto tiles = make_tiles(pass.shading.camera.width(), pass.shading.camera.height(), pass.tile);
  if (pass.progress) pass.progress->start(tiles.size());
  // One task per tile (simple_partitioner, grain 1): tiles differ wildly in cost, since a
  // tile full of cache misses costs a hundred times one full of hits.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t i = range.begin(); i != range.end(); ++i) {
                        // Relaxed: a request to stop early; nothing is published through the flag.
                        if (pass.cancel && pass.cancel->load(std::memory_order_relaxed)) return;
                        trace_tile(pass, tiles[i]);
                        if (pass.progress) pass.progress->advance();
                      }
                    },
                    tbb::simple_partitioner());
  if (pass.progress) pass.progress->finish();
}

}  // namespace icr
