/*
 * test_pixel_candidates.cpp: the camera samples' lookup modes (LookupMode) compute what walking
 * the octree for every sample computes. On the benchmark Cornell box at 1 thread, for every
 * cache variant, and in the deterministic mode at 2 threads: the same records, field for field
 * and in the same order (hits and misses are exactly the walk's).
 *  - sample (each sample interpolates from its tile's gathered candidate set): pixels equal up
 *    to float summation order (relative 1e-4);
 *  - pixel (a pixel's later samples take its last answer, cache/pixel_irradiance.h): the image
 *    within a small fraction of its own pixel noise of the walk's (bands below).
 * The sets and the pixels' answers must also really serve: every camera sample's lookup comes
 * from the set, one gather serves more than one pixel, and most samples take their pixel's answer.
 * On the glossy Cornell box, whose paths look up again beyond glossy and specular events, the same
 * holds, with the tile's sets and octree walks both answering.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

struct Rendered {
  Film film;
  RenderStats stats;
  std::vector<Record> records;  // the cache's, in index order
};

// `adaptive`: adaptive sampling at its default threshold (up to 4 samples); false: 4 each.
// `glossy`: the glossy Cornell box (a mirror block, glass and Phong lobes, tests/data), whose
// paths look up again where their glossy and specular events land.
Rendered render(LookupMode lookups, CacheVariant variant, int threads, bool deterministic, bool overture = true,
                bool adaptive = true, bool glossy = false) {
  SceneDesc desc = test::load_desc(glossy ? test::source_dir() / "tests" / "data" / "cornell-glossy-small.json"
                                          : test::source_dir() / "scenes" / "cornell.json");
  desc.camera.width = 150;
  desc.camera.height = 100;
  desc.render.spp = 4;
  desc.render.lookups = lookups;
  if (!adaptive) desc.render.noise_threshold = 0;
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

// `mode` against the walk: the same records and hits; pixels within `max_relative` of the walk's
// (relative to 1e-3 + |walk|) and `max_absolute`, and the images' RMSE (pixels clamped to 1) at
// most `max_rmse`.
void expect_same_computation(LookupMode mode, CacheVariant variant, int threads, bool deterministic, bool adaptive,
                             float max_relative, float max_absolute, double max_rmse, bool glossy = false) {
  const Rendered walk = render(LookupMode::walk, variant, threads, deterministic, true, adaptive, glossy);
  const Rendered other = render(mode, variant, threads, deterministic, true, adaptive, glossy);
  EXPECT_EQ(walk.stats.totals.candidate_gathers, 0u);
  EXPECT_EQ(other.stats.totals.lookups, walk.stats.totals.lookups);
  EXPECT_EQ(other.stats.totals.interpolated, walk.stats.totals.interpolated) << "hits and misses differ";
  ASSERT_EQ(other.records.size(), walk.records.size());
  for (size_t i = 0; i < walk.records.size(); ++i)
    ASSERT_TRUE(same_record(other.records[i], walk.records[i])) << "record " << i;
  ASSERT_EQ(other.film.pixels.size(), walk.film.pixels.size());
  float relative = 0, absolute = 0;
  for (size_t i = 0; i < walk.film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float a = walk.film.pixels[i][c], b = other.film.pixels[i][c];
      relative = std::max(relative, std::fabs(a - b) / (1e-3f + std::fabs(a)));
      absolute = std::max(absolute, std::fabs(a - b));
    }
  const double difference = rmse(other.film, walk.film);
  std::printf("largest pixel difference %.2e (relative %.2e), RMSE %.2e\n", double(absolute), double(relative), difference);
  EXPECT_LE(relative, max_relative) << "largest relative pixel difference";
  EXPECT_LE(absolute, max_absolute) << "largest pixel difference";
  EXPECT_LE(difference, max_rmse);
}

// Summation order alone: the set sums its candidates in index order, the walk in octree order.
void expect_sets_compute_what_the_walk_computes(CacheVariant variant, int threads = 1, bool deterministic = false) {
  expect_same_computation(LookupMode::sample, variant, threads, deterministic, true, 1e-4f, 1e-4f, 1e-5);
}

// Fixed sampling: with adaptive sampling a pixel's count of samples follows its values, which
// the pixels' answers move a little, so a pixel near the noise threshold may take another
// batch, and its samples may make records (Sponza at 600x400: 6 more of 12,193).
// The pixels' answers change a pixel by the irradiance's variation across it, times the share
// of indirect light in the pixel. Measured on this 150x100 box (pixels 4x the default's): RMSE
// 3.6e-4 to 3.8e-4, against the image's own pixel noise of about 5e-3 (the default render's RMSE
// against its reference: in quadrature, +0.3%); the largest pixel difference 6.5e-3 to 9e-3 (a
// dark pixel in the floor's contact shadow, where indirect light is all there is). The bands
// allow about 2x.
void expect_pixel_answers_compute_what_the_walk_computes(CacheVariant variant, int threads = 1, bool deterministic = false) {
  expect_same_computation(LookupMode::pixel, variant, threads, deterministic, false, 1.0f, 0.02f, 8e-4);
}

TEST(PixelCandidates, TraComputesWhatTheWalkComputes) { expect_sets_compute_what_the_walk_computes(CacheVariant::tra); }
TEST(PixelCandidates, LckComputesWhatTheWalkComputes) { expect_sets_compute_what_the_walk_computes(CacheVariant::lck); }
TEST(PixelCandidates, LwComputesWhatTheWalkComputes) { expect_sets_compute_what_the_walk_computes(CacheVariant::lw); }
TEST(PixelCandidates, WfComputesWhatTheWalkComputes) { expect_sets_compute_what_the_walk_computes(CacheVariant::wf); }
TEST(PixelCandidates, DeterministicPassesComputeWhatTheWalkComputes) {
  expect_sets_compute_what_the_walk_computes(CacheVariant::wf, 2, true);
}

TEST(PixelAnswers, TraComputesWhatTheWalkComputes) { expect_pixel_answers_compute_what_the_walk_computes(CacheVariant::tra); }
TEST(PixelAnswers, LwComputesWhatTheWalkComputes) { expect_pixel_answers_compute_what_the_walk_computes(CacheVariant::lw); }
TEST(PixelAnswers, WfComputesWhatTheWalkComputes) { expect_pixel_answers_compute_what_the_walk_computes(CacheVariant::wf); }
TEST(PixelAnswers, DeterministicPassesComputeWhatTheWalkComputes) {
  expect_pixel_answers_compute_what_the_walk_computes(CacheVariant::wf, 2, true);
}

// Lookups seen through glossy and specular events: the tile's sets answer where they cover, the
// octree walk where such lookups land too far apart (NearbySets); summation order alone again.
TEST(PixelCandidates, GlossyPathsComputeWhatTheWalkComputes) {
  expect_same_computation(LookupMode::sample, CacheVariant::wf, 1, false, true, 1e-4f, 1e-4f, 1e-5, true);
}

// The same with the pixels' answers (one for hits, one for surfaces seen through events).
// Measured: RMSE 2.0e-4 against the walk's, largest pixel difference 6.0e-3 (the bands as for the
// plain box).
TEST(PixelAnswers, GlossyPathsComputeWhatTheWalkComputes) {
  expect_same_computation(LookupMode::pixel, CacheVariant::wf, 1, false, false, 1.0f, 0.02f, 8e-4, true);
}

// On the glossy box both of NearbySets' answers serve: most camera lookups come from a set, and
// some, seen through glossy lobes no set covers, walk the octree (they count as no set's).
// Measured: 41,057 of 46,009 lookups from a set, 5,289 gathers.
TEST(PixelCandidates, GlossyPathsTakeSetsAndWalks) {
  const Rendered run = render(LookupMode::sample, CacheVariant::wf, 1, false, false, true, true);
  const ThreadStats& t = run.stats.totals;
  ASSERT_GT(t.lookups, 10000u);
  EXPECT_GT(double(t.candidate_lookups), 0.5 * double(t.lookups)) << t.candidate_lookups << " of " << t.lookups;
  EXPECT_LT(t.candidate_lookups, t.lookups) << "no lookup walked";
  EXPECT_LT(double(t.candidate_gathers), 0.5 * double(t.candidate_lookups)) << t.candidate_gathers << " gathers";
}

// Without the overture every lookup is a camera sample's (one bounce: no deeper lookups), and
// the set answers all of them, gathered less than once per pixel (4 samples each): a set
// covers a few pixels' footprints and stays with the tile from pixel to pixel.
TEST(PixelCandidates, AnswerEveryCameraSampleLookup) {
  const Rendered sets = render(LookupMode::sample, CacheVariant::wf, 1, false, false);
  const ThreadStats& t = sets.stats.totals;
  ASSERT_GT(t.lookups, 10000u);
  EXPECT_EQ(t.candidate_lookups, t.lookups);
  EXPECT_EQ(t.pixel_reuses, 0u);
  EXPECT_LT(double(t.candidate_gathers), 0.15 * double(t.lookups)) << t.candidate_gathers << " gathers";
}

// With 4 samples a pixel, at most 3 of 4 can take the first one's answer; nearly all do on the
// box's flat walls (the rest: pixels on edges and on records' borders).
TEST(PixelAnswers, MostSamplesTakeTheirPixelsAnswer) {
  const Rendered run = render(LookupMode::pixel, CacheVariant::wf, 1, false, false);
  const ThreadStats& t = run.stats.totals;
  ASSERT_GT(t.lookups, 10000u);
  EXPECT_LE(t.pixel_reuses, t.lookups * 3 / 4);
  EXPECT_GT(double(t.pixel_reuses), 0.6 * double(t.lookups)) << t.pixel_reuses << " of " << t.lookups;
  EXPECT_EQ(t.pixel_reuses + t.candidate_lookups, t.lookups);
}

}  // namespace
}  // namespace icr
