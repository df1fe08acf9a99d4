/*
 * pass_context.h: what every task of one rendering pass (the overture or the final pass)
 * shares: the read-only shading context, the irradiance cache, the film (null during the
 * overture), the per-thread statistics, the progress display and the pass's geometry (tile
 * size, pixel stride). In a deterministic pass each tile runs with its own copy, whose
 * tile_records holds the tile's records of the pass (the shared cache is then read-only).
 * A set cancel flag makes the pass skip its remaining tiles (the viewer's camera moves).
 */
#pragma once
#include <atomic>

#include <tbb/enumerable_thread_specific.h>

#include "cache/cache.h"
#include "core/defaults.h"
#include "core/large_buffer.h"
#include "core/progress.h"
#include "film/film.h"
#include "gi/context.h"
#include "tasks/thread_stats.h"
#include "tasks/tile_records.h"

namespace icr {

// Camera samples each pixel took, row-major (a frame's worth: a large buffer).
using SampleCounts = std::vector<uint32_t, LargeBufferAllocator<uint32_t>>;

struct PassContext {
  ShadingContext shading;
  IrradianceCache* cache = nullptr;        // null unless --gi ic
  Film* film = nullptr;                    // null in the overture: cache work only
  int stride = 1;                          // the overture samples every stride-th pixel
  int tile = kDefaultTile;
  tbb::enumerable_thread_specific<ThreadStats>* stats = nullptr;
  Progress* progress = nullptr;            // null: no progress display
  TileRecords* tile_records = nullptr;     // deterministic pass: this tile's records; null: free mode
  SampleCounts* samples_taken = nullptr;  // camera samples of each pixel (row-major); null: not kept
  const std::atomic<bool>* cancel = nullptr;  // set: the remaining tiles are skipped; null: never
  // false: the cache is read only, and a lookup that finds no record gives no indirect light
  // (the viewer's preview: direct light plus what the cache already holds).
  bool new_records = true;

  // The overture pass before this (final) pass: cache work at every stride-th pixel, no film,
  // no progress display.
  PassContext overture(int overture_stride) const {
    PassContext pass = *this;
    pass.film = nullptr;
    pass.stride = overture_stride;
    pass.progress = nullptr;
    return pass;
  }
};

struct Tile {
  int x0, y0, x1, y1;
};

}  // namespace icr
