/*
 * test_cache_variants.cpp: the four access variants rendering the benchmark Cornell box.
 *  - Sample counts at 2 and 8 threads: WF within a few percent of TRA's count (it shares every
 *    record the moment it is published), LCK about TRA, LW above WF (within a frame its threads
 *    share nothing they compute).
 *  - Images: every variant at every thread count agrees with TRA within the image test's
 *    tolerance (RMSE 0.011 over pixels clamped to 1) and has the same mean within 1%.
 *  - Every variant reports records_lost = 0.
 *  - Without a renderer: a record inserted by one thread is seen by another at once in WF and
 *    LCK, and in LW only after the frame ends.
 * Rendered at 300x200 with one camera sample per pixel to keep the suite quick; record counts
 * depend on hit points and the pixel-based spacing, so they behave as at full size.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <map>
#include <thread>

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
  std::vector<uint64_t> records_per_thread;  // LW only
};

const VariantRun& run(CacheVariant variant, int threads) {
  static std::map<std::pair<int, int>, VariantRun> runs;  // rendered once, shared by the tests below
  const auto key = std::make_pair(int(variant), threads);
  if (auto it = runs.find(key); it != runs.end()) return it->second;
  const auto out = test::render_desc(small_cornell(), variant, threads);
  return runs[key] = VariantRun{out.film, out.stats.cache.records, out.stats.cache.records_lost,
                                out.stats.cache.records_per_thread};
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
  // LW's extra records are the ones two threads computed for the same spot, so they appear only
  // when the threads really shared the work: on a loaded machine one thread of two can get
  // almost every tile, and LW then computes what TRA does. A starved thread is reported, and
  // LW must then still not fall below WF by more than WF's own spread.
  const auto& per_thread = run(CacheVariant::lw, threads).records_per_thread;
  const double busiest = double(*std::max_element(per_thread.begin(), per_thread.end()));
  const double share_of_others = 1.0 - busiest / lw;
  if (share_of_others >= 0.25) {
    EXPECT_GT(lw, wf * 1.02) << "LW shares nothing within a frame, so it should compute more records";
  } else {
    std::printf("LW at %d threads: the other threads computed only %.0f%% of the records (a loaded machine); "
                "checking LW >= 0.97 WF only\n", threads, 100 * share_of_others);
    EXPECT_GE(lw, wf * 0.97);
  }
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

// What the record counts above rest on, without a scheduler in the way: a record one thread
// inserts is visible to another thread at once in WF and LCK, and in LW only after end_frame().
bool seen_by_another_thread(CacheVariant variant, bool end_frame_between) {
  CacheConfig config;
  config.lo = Vec3(0);
  config.hi = Vec3(1);
  config.accuracy = 0.2f;
  config.threads = 2;
  auto cache = make_cache(variant, config);
  Record r;
  r.position = Vec3(0.5f);
  r.normal = Vec3(0, 0, 1);
  r.irradiance = Vec3(1);
  r.radius = 0.1f;
  // The inserting thread stays alive until the lookup is done: a thread started after it ends
  // may get its id, and with it its LW local cache.
  std::promise<void> inserted, looked_up;
  std::thread writer([&] {
    cache->insert(r);
    inserted.set_value();
    looked_up.get_future().wait();
  });
  inserted.get_future().wait();
  if (end_frame_between) cache->end_frame();  // LW merges every thread's local cache, live or not
  bool found = false;
  std::thread reader([&] {
    Vec3 e;
    found = cache->lookup(r.position, r.normal, 0, e);
  });
  reader.join();
  looked_up.set_value();
  writer.join();
  return found;
}

TEST(RecordSharing, WfAndLckShareAtOnceLwAtTheFrameEnd) {
  EXPECT_TRUE(seen_by_another_thread(CacheVariant::wf, false));
  EXPECT_TRUE(seen_by_another_thread(CacheVariant::lck, false));
  EXPECT_FALSE(seen_by_another_thread(CacheVariant::lw, false)) << "LW must not share within a frame";
  EXPECT_TRUE(seen_by_another_thread(CacheVariant::lw, true)) << "LW merges its local caches at the frame end";
}

}  // namespace
}  // namespace icr
