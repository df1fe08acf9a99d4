/*
 * task_graph.h: one rendering pass as a TBB task graph. Every tile is a tile-trace task; a
 * cache miss inside one spawns the irradiance-evaluate tasks (hemisphere rows) and then the
 * cache-insert step. Work stealing balances tiles across the arena's threads. A tile runs
 * whole or not at all: a cancelled pass (PassContext::cancel) leaves no half-computed record.
 */
#pragma once
#include <vector>

#include "tasks/pass_context.h"

namespace icr {

std::vector<Tile> make_tiles(int width, int height, int tile_size);
void run_pass(const PassContext& pass);

}  // namespace icr
