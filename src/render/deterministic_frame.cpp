/*
 * deterministic_frame.cpp: see deterministic_frame.h.
 */
#include "render/deterministic_frame.h"

#include "core/clock.h"
#include "tasks/cache_insert.h"
#include "tasks/deterministic_pass.h"
#include "tasks/tile_loop.h"

namespace icr {

std::vector<int> deterministic_overture_strides(int tile) {
  constexpr int finest = kDeterministicFinestStride;
  std::vector<int> strides;
  int coarsest = finest;
  while (coarsest * 2 <= tile) coarsest *= 2;
  for (int s = coarsest; s > finest; s /= 2) strides.push_back(s);
  strides.push_back(finest);
  return strides;
}

namespace {

// One pass: this process's tiles (every tile, or the ones this rank claims), then every rank's
// records of the pass published into the cache in tile order, on every rank alike.
void run_and_publish(const PassContext& pass, const std::vector<Tile>& tiles, Cluster& cluster) {
  RecordsByTile records;
  if (cluster.size() == 1) {
    records = run_deterministic_pass(pass, tiles, all_tiles(tiles.size()));
  } else {
    cluster.begin_tiles(tiles.size());
    records = run_claimed_pass(pass, tiles, [&cluster](size_t& index) { return cluster.next_tile(index); });
    cluster.share_records(records);
  }
  if (!pass.cache) return;
  const RadiusFloor floor = image_radius_floor(pass);
  publish_records(*pass.cache, records, pass.shading.settings.neighbour_clamp ? &floor : nullptr);
}

}  // namespace

double render_deterministic_frame(const PassContext& final_pass, const std::vector<int>& overture_strides,
                                  Cluster& cluster) {
  const auto tiles = make_tiles(final_pass.shading.camera.width(), final_pass.shading.camera.height(), final_pass.tile);
  const auto start = Clock::now();
  for (const int stride : overture_strides) run_and_publish(final_pass.overture(stride), tiles, cluster);
  const double overture_seconds = seconds_since(start);
  run_and_publish(final_pass, tiles, cluster);
  // Each rank's film holds its own tiles and is black elsewhere: the sum is rank 0's image.
  if (cluster.size() > 1) cluster.assemble(*final_pass.film);
  return overture_seconds;
}

}  // namespace icr
