/*
 * tile_loop.cpp: see tile_loop.h.
 */
#include "tasks/tile_loop.h"

#include <numeric>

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

void run_tile(const PassContext& pass, const std::vector<Tile>& tiles, size_t index, RecordsByTile* records) {
  if (records) {
    TileRecords own;
    PassContext tile_pass = pass;
    tile_pass.tile_records = &own;
    trace_tile(tile_pass, tiles[index]);
    (*records)[index] = own.take();  // each task writes only its own tile's list
  } else {
    trace_tile(pass, tiles[index]);
  }
  if (pass.progress) pass.progress->advance();
}

void run_tiles(const PassContext& pass, const std::vector<Tile>& tiles, const std::vector<size_t>& which,
               RecordsByTile* records) {
  if (pass.progress) pass.progress->start(which.size());
  // One task per tile (simple_partitioner, grain 1): tiles differ wildly in cost, since a
  // tile full of cache misses costs a hundred times one full of hits.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 1),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t k = range.begin(); k != range.end(); ++k) {
                        // Relaxed: a request to stop early; nothing is published through the flag.
                        if (pass.cancel && pass.cancel->load(std::memory_order_relaxed)) return;
                        run_tile(pass, tiles, which[k], records);
                      }
                    },
                    tbb::simple_partitioner());
  if (pass.progress) pass.progress->finish();
}

void run_pass(const PassContext& pass) {
  const auto tiles = make_tiles(pass.shading.camera.width(), pass.shading.camera.height(), pass.tile);
  run_tiles(pass, tiles, all_tiles(tiles.size()), nullptr);
}

std::vector<size_t> all_tiles(size_t count) {
  std::vector<size_t> indices(count);
  std::iota(indices.begin(), indices.end(), size_t(0));
  return indices;
}

}  // namespace icr
