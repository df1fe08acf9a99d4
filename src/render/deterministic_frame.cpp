/*
 * deterministic_frame.cpp: see deterministic_frame.h.
 */
#include "render/deterministic_frame.h"

#include "core/clock.h"
#include "tasks/deterministic_pass.h"
#include "tasks/task_graph.h"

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

double render_deterministic_frame(const PassContext& final_pass, const std::vector<int>& overture_strides) {
  const auto tiles = make_tiles(final_pass.shading.camera.width(), final_pass.shading.camera.height(), final_pass.tile);
  const auto which = all_tiles(tiles.size());
  const auto start = Clock::now();
  for (const int stride : overture_strides) {
    PassContext overture = final_pass;
    overture.film = nullptr;
    overture.stride = stride;
    overture.progress = nullptr;
    publish_records(*final_pass.cache, run_deterministic_pass(overture, tiles, which));
  }
  const double overture_seconds = seconds_since(start);
  publish_records(*final_pass.cache, run_deterministic_pass(final_pass, tiles, which));
  return overture_seconds;
}

}  // namespace icr
