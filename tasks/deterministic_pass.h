/*
 * deterministic_pass.h: one pass of a deterministic render (--deterministic). Like run_pass
 * (tile_loop.h), one task per tile, in the same tile loop, but the tiles share nothing they
 * compute during the pass: each reads the shared cache, which no one writes meanwhile, and its
 * own TileRecords (tile_records.h). What a tile computes then depends on the tile and the
 * cache's state at the pass's start alone, never on which thread ran it or when.
 *
 * Parameters: the pass (film null for an overture pass at pass.stride), the frame's tiles
 * (make_tiles) and `which`: the indices of the tiles this process renders (all of them, or a
 * rank's share in a distributed render).
 * Returns the pass's records by tile index: tiles.size() lists, empty for tiles not in `which`.
 * It publishes nothing: the caller hands the result to publish_records once the pass is over.
 */
#pragma once
#include <functional>
#include <vector>

#include "tasks/pass_context.h"
#include "tasks/tile_records.h"

namespace icr {

RecordsByTile run_deterministic_pass(const PassContext& pass, const std::vector<Tile>& tiles,
                                     const std::vector<size_t>& which);

// Gives the index of the next tile to render, false once there is none; never called by two
// threads at once.
using NextTile = std::function<bool(size_t& index)>;

// The same pass over the tiles that `next_tile` hands out, claimed one at a time as threads
// free up (a rank of a distributed render takes tiles from a counter shared by all ranks).
RecordsByTile run_claimed_pass(const PassContext& pass, const std::vector<Tile>& tiles, const NextTile& next_tile);

}  // namespace icr
