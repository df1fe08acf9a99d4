/*
 * test_cache_variants.cpp: the four access variants rendering the benchmark Cornell box.
 *  - Sample counts at 2 and 8 threads: WF within a few percent of TRA's count (it shares every
 *    record the moment it is published), LCK about TRA, LW above WF (within a frame its threads
 *    share nothing they compute).
 *  - Images: every variant at every thread count agrees with TRA within the image test's
 *    tolerance (RMSE 0.011 over pixels clamped to 1) and has the same mean within 1%.
 *  - Every variant reports records_lost = 0.
 * Rendered at 300x200 with one camera sample per pixel to keep the suite quick; record counts
 * depend on hit points and the pixel-based spacing, so they behave as at full size.
 */
#include <gtest/gtest.h>

#include <map>

#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

SceneDesc small_cornell() {
  SceneDesc desc = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
  desc.camera.width = 300;
  desc.camera.height = 200;
  desc.render.spp = 4;
  return desc;
}

struct VariantRun {
  Film film;
  uint64_t records;
  uint64_t lost;
};

const VariantRun& run(CacheVariant variant, int threads) {
  static std::map<std::pair<int, int>, VariantRun> runs;  // rendered once, shared by the tests below
  const auto key = std::make_pair(int(variant), threads);
  if (auto it = runs.find(key); it != runs.end()) return it->second;
  const auto out = test::render_desc(small_cornell(), variant, threads);
  return runs[key] = VariantRun{out.film, out.stats.cache.records, out.stats.cache.records_lost};
}

class VariantsAt : public ::testing::TestWithParam<int> {};

TEST_P(VariantsAt, RecordCountsComparedWithTra) {
  const int threads = GetParam();
  const double tra = double(run(CacheVariant::tra, 1).records);
  const double wf = double(run(CacheVariant::wf, threads).records);
  const double lck = double(run(CacheVariant::lck, threads).records);
  const double lw = double(run(CacheVariant::lw, threads).records);
  std::printf("records at %d threads: tra %.0f, wf %.0f, lck %.0f, lw %.0f\n", threads, tra, wf, lck, lw);
  EXPECT_NEAR(wf / tra, 1.0, 0.05);
  EXPECT_NEAR(lck / tra, 1.0, 0.05);
  EXPECT_GT(lw, wf * 1.02) << "LW shares nothing within a frame, so it should compute more records";
}

TEST_P(VariantsAt, ImagesAgreeWithTra) {
  const int threads = GetParam();
  const Film& tra = run(CacheVariant::tra, 1).film;
  for (CacheVariant v : {CacheVariant::wf, CacheVariant::lck, CacheVariant::lw}) {
    const VariantRun& r = run(v, threads);
    EXPECT_LT(rmse(r.film, tra), 0.011) << variant_name(v);
    const Vec3 mean = r.film.mean(), tra_mean = tra.mean();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], tra_mean[c], 0.01 * tra_mean[c]) << variant_name(v);
    EXPECT_EQ(r.lost, 0u) << variant_name(v);
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, VariantsAt, ::testing::Values(2, 8));

}  // namespace
}  // namespace icr
