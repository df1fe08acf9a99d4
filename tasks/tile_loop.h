/*
 * tile_loop.h: the tile loop of a rendering pass, a tbb::parallel_for with one task per tile
 * (the tiles share no dependency, so no flow graph): each task is a tile trace, and a cache
 * miss inside one runs the irradiance-evaluate tasks (hemisphere rows) and then the cache
 * insert. Work stealing balances the tiles over the arena's threads. The same loop serves
 * free passes and deterministic ones (deterministic_pass.h), which give it a sink for each
 * tile's records. A tile runs whole or not at all: a cancelled pass (PassContext::cancel) leaves
 * no half-computed record.
 */
#pragma once
#include <vector>

#include "tasks/pass_context.h"
#include "tasks/tile_records.h"

namespace icr {

std::vector<Tile> make_tiles(int width, int height, int tile_size);

// The tile loop of every pass: traces tiles[which[k]] for each k, one task per tile. Without
// `records` (a free pass) each tile's records go into the cache as they are computed; with it
// (a deterministic pass) each tile keeps its own (pass.tile_records), which end in
// (*records)[index] (tiles.size() lists) for the caller to publish.
void run_tiles(const PassContext& pass, const std::vector<Tile>& tiles, const std::vector<size_t>& which,
               RecordsByTile* records);
// One tile of run_tiles.
void run_tile(const PassContext& pass, const std::vector<Tile>& tiles, size_t index, RecordsByTile* records);

// A free pass over the whole frame.
void run_pass(const PassContext& pass);

// 0, 1, ..., count - 1: every tile.
std::vector<size_t> all_tiles(size_t count);

}  // namespace icr
