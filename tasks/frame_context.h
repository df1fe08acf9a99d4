/*
 * frame_context.h: what every task of one rendering pass shares: the read-only shading
 * context, the irradiance cache, the film (null during the overture), the per-thread
 * statistics and the pass's geometry (tile size, pixel stride).
 */
#pragma once
#include <atomic>

#include <tbb/enumerable_thread_specific.h>

#include "cache/cache.h"
#include "gi/context.h"
#include "render/film.h"

namespace icr {

class Progress;

struct FrameContext {
  ShadingContext shading;
  IrradianceCache* cache = nullptr;        // null unless --gi ic
  Film* film = nullptr;                    // null in the overture: cache work only
  int stride = 1;                          // the overture samples every stride-th pixel
  int tile = 16;
  tbb::enumerable_thread_specific<ThreadStats>* stats = nullptr;
  Progress* progress = nullptr;
};

struct Tile {
  int x0, y0, x1, y1;
};

}  // namespace icr
