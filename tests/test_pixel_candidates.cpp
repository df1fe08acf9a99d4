/*
 * test_pixel_candidates.cpp: camera samples answering their lookups from a tile's gathered
 * candidate set (tasks/cached_indirect.h) compute what walking the octree for every
 * sample computes. On the benchmark Cornell box at 1 thread, for every cache variant, and in
 * the deterministic mode at 2 threads: the same records, field for field and in the same order
 * (hits and misses are exactly the walk's), and pixels equal up to float summation order
 * (relative 1e-4). The set must also really serve: every camera sample's lookup comes from it,
 * and one gather serves the samples of more than one pixel.
 */
#include <gtest/gtest.h>

#include <cmath>

#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

struct Rendered {
  Film film;
  RenderStats stats;
  std::vector<Record> records;  // the cache's, in index order
};

Rendered render(bool pixel_candidates, CacheVariant variant, int threads, bool deterministic, bool overture = true) {
  SceneDesc desc = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
  desc.camera.width = 150;
  desc.camera.height = 100;
  desc.render.spp = 4;
  desc.render.pixel_candidates = pixel_candidates;
  desc.render.overture = overture;
  const Scene scene = load_scene(desc);
  RenderOptions options;
  options.threads = threads;
  options.cache = variant;
  options.deterministic = deterministic;
  Renderer renderer(scene, desc, options);
  Rendered run;
  run.film = renderer.render_frame(run.stats);
  const Octree& tree = renderer.cache()->global();
  for (uint32_t i = 0; i < tree.records_reserved(); ++i) run.records.push_back(tree.record(i));
  return run;
}

bool same(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

bool same_record(const Record& a, const Record& b) {
  bool equal = same(a.position, b.position) && same(a.normal, b.normal) && same(a.irradiance, b.irradiance) &&
               a.radius == b.radius && a.level == b.level;
  for (int c = 0; c < 3; ++c) equal = equal && same(a.rot_grad[c], b.rot_grad[c]) && same(a.trans_grad[c], b.trans_grad[c]);
  return equal;
}

void expect_same_computation(CacheVariant variant, int threads, bool deterministic) {
  const Rendered walk = render(false, variant, threads, deterministic);
  const Rendered sets = render(true, variant, threads, deterministic);
  EXPECT_EQ(walk.stats.totals.candidate_gathers, 0u);
  EXPECT_EQ(sets.stats.totals.lookups, walk.stats.totals.lookups);
  EXPECT_EQ(sets.stats.totals.interpolated, walk.stats.totals.interpolated) << "hits and misses differ";
  ASSERT_EQ(sets.records.size(), walk.records.size());
  for (size_t i = 0; i < walk.records.size(); ++i)
    ASSERT_TRUE(same_record(sets.records[i], walk.records[i])) << "record " << i;
  ASSERT_EQ(sets.film.pixels.size(), walk.film.pixels.size());
  float worst = 0;
  for (size_t i = 0; i < walk.film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float a = walk.film.pixels[i][c], b = sets.film.pixels[i][c];
      worst = std::max(worst, std::fabs(a - b) / (1e-3f + std::fabs(a)));
    }
  EXPECT_LT(worst, 1e-4f) << "largest relative pixel difference";
}

TEST(PixelCandidates, TraComputesWhatTheWalkComputes) { expect_same_computation(CacheVariant::tra, 1, false); }
TEST(PixelCandidates, LckComputesWhatTheWalkComputes) { expect_same_computation(CacheVariant::lck, 1, false); }
TEST(PixelCandidates, LwComputesWhatTheWalkComputes) { expect_same_computation(CacheVariant::lw, 1, false); }
TEST(PixelCandidates, WfComputesWhatTheWalkComputes) { expect_same_computation(CacheVariant::wf, 1, false); }
// Without the overture every lookup is a camera sample's (one bounce: no deeper lookups), and
// the set answers all of them, gathered less than once per pixel (4 samples each): a set
// covers a few pixels' footprints and stays with the tile from pixel to pixel.
TEST(PixelCandidates, AnswerEveryCameraSampleLookup) {
  const Rendered sets = render(true, CacheVariant::wf, 1, false, false);
  const ThreadStats& t = sets.stats.totals;
  ASSERT_GT(t.lookups, 10000u);
  EXPECT_EQ(t.candidate_lookups, t.lookups);
  EXPECT_LT(double(t.candidate_gathers), 0.15 * double(t.lookups)) << t.candidate_gathers << " gathers";
}

TEST(PixelCandidates, DeterministicPassesComputeWhatTheWalkComputes) {
  expect_same_computation(CacheVariant::wf, 2, true);
}

}  // namespace
}  // namespace icr
