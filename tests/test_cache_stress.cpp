/*
 * test_cache_stress.cpp: the shared cache variants (lck, lw, wf) under many threads making
 * concurrent inserts and lookups, then checked:
 *  - every thread finds each record it inserted right after inserting it (read-your-writes);
 *  - afterwards a lookup at each record's own position and normal returns that record's value;
 *  - no record is torn: each stored record matches the checksum written beside it;
 *  - the counts add up (records held = records inserted) and records_lost = 0;
 *  - stored through neighbour clamping (insert_clamped), which shrinks published radii while
 *    others read them, every radius stays within the records' range and the rest holds.
 * Runs in the "stress" label, which .ci/run also builds and runs under ThreadSanitizer.
 * ICRENDER_STRESS_SCALE (default 1) multiplies the operation counts; ICRENDER_SOAK_SECONDS
 * turns the 64-thread case into a soak of that many seconds, or of kSoakRecords records when
 * those come first (the cache's 2 GiB cap holds about 2 million of these sparse, tiny-radius
 * records, each listed in several octree nodes: a soak runs until
 * its time is up, not until the machine is fast enough to fill the cap).
 */
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#include "cache/cache.h"
#include "core/rng.h"

namespace icr {
namespace {

double env_number(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

// How the workers store their records: as they are, or through neighbour clamping
// (insert_clamped), which also shrinks records other threads published and may be reading.
enum class Stores { plain, clamped };

// The records' radii and the lookups' accuracy. Plain: small, sparse spheres. Clamped: large
// radii (a record's clamping ball holds a few same-facing neighbours, whatever the operation
// count) at a small accuracy (its lookup sphere, a R, still holds almost none); the clamp's
// floor lies inside the range, so a clamped radius stays within it.
struct StressShape {
  float least_radius, largest_radius, accuracy, clamp_floor;
};
constexpr StressShape kPlainShape{0.002f, 0.052f, 0.2f, 0.0f};
constexpr StressShape kClampedShape{0.1f, 0.5f, 0.05f, 0.15f};
const StressShape& shape_of(Stores stores) { return stores == Stores::plain ? kPlainShape : kClampedShape; }

// A record whose irradiance encodes who made it. Positions follow an additive recurrence
// (Roberts' R3 sequence) over a global index, so no two records share a position.
Record make_record(uint32_t thread, uint32_t i, const StressShape& shape) {
  const double u = double(thread) * 1048576.0 + double(i) + 1;
  auto frac = [](double x) { return float(x - std::floor(x)); };
  Rng rng(thread, i, 0x57e55);
  Record r;
  r.position = {frac(0.5 + u * 0.8191725133961645), frac(0.5 + u * 0.6710436067037893),
                frac(0.5 + u * 0.5497004779019703)};
  const float z = 2 * rng.uniform() - 1, phi = 2 * kPi * rng.uniform(), s = std::sqrt(1 - z * z);
  r.normal = {s * std::cos(phi), s * std::sin(phi), z};
  r.irradiance = {float(thread + 1), float(i % 1000) + 1.0f, 1.0f};
  r.radius = shape.least_radius + (shape.largest_radius - shape.least_radius) * rng.uniform();
  return r;
}

bool close_to(Vec3 a, Vec3 b) { return length(a - b) <= 1e-3f * length(b); }

struct Outcome {
  std::atomic<uint64_t> inserted{0}, own_found{0}, own_missed{0}, lookups{0};
};

// Plain std::threads, not TBB: Debian's libtbb is not built with ThreadSanitizer, so the
// happens-before edges of its scheduler are invisible to TSan and would show as false races.
// The caches themselves do not care which threads call them (LW's thread-local caches are
// keyed by the calling thread).
constexpr uint64_t kSoakRecords = 1500000;

void hammer(IrradianceCache& cache, int threads, uint32_t per_thread, Outcome& out,
            double soak_seconds, Stores stores = Stores::plain) {
  const StressShape& shape = shape_of(stores);
  const RadiusFloor floor = [&shape](Vec3) { return shape.clamp_floor; };
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&](int t) {
    Rng rng(uint32_t(t), 99);
    for (uint32_t i = 0;; ++i) {
      const bool soak = soak_seconds > 0;
      if (!soak && i >= per_thread) break;
      // relaxed: a budget; overshooting it by a few records per thread is harmless.
      if (soak && (i & 255) == 0 &&
          (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > soak_seconds ||
           out.inserted.load(std::memory_order_relaxed) >= kSoakRecords))
        break;
      const Record r = make_record(uint32_t(t), i, shape);
      if (stores == Stores::plain) {
        cache.insert(r);
      } else {
        Record clamped = r;
        cache.insert_clamped(clamped, floor);
      }
      out.inserted.fetch_add(1, std::memory_order_relaxed);  // relaxed: a tally read after the join
      Vec3 e;
      if (cache.lookup(r.position, r.normal, 0, e) && close_to(e, r.irradiance))
        out.own_found.fetch_add(1, std::memory_order_relaxed);  // relaxed: tally
      else
        out.own_missed.fetch_add(1, std::memory_order_relaxed);  // relaxed: tally
      for (int k = 0; k < 4; ++k) {  // lookups anywhere, racing other threads' inserts
        const Vec3 p(rng.uniform(), rng.uniform(), rng.uniform());
        cache.lookup(p, normalize(Vec3(rng.uniform() - 0.5f, 0.5f, rng.uniform() - 0.5f)), 0, e);
      }
      out.lookups.fetch_add(5, std::memory_order_relaxed);  // relaxed: tally
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  for (auto& th : pool) th.join();
}

void check_variant(CacheVariant variant, int threads, uint32_t per_thread, double soak_seconds = 0,
                   Stores stores = Stores::plain) {
  CacheConfig config;
  config.lo = Vec3(0);
  config.hi = Vec3(1);
  config.accuracy = shape_of(stores).accuracy;
  config.threads = threads;
  config.max_bytes = size_t(2) << 30;
  auto cache = make_cache(variant, config);
  Outcome out;
  hammer(*cache, threads, per_thread, out, soak_seconds, stores);
  cache->end_frame();
  const uint64_t inserted = out.inserted.load(std::memory_order_relaxed);  // relaxed: the workers have been joined
  SCOPED_TRACE(std::string(variant_name(variant)) + " at " + std::to_string(threads) + " threads, " +
               std::to_string(inserted) + " inserts");

  EXPECT_EQ(out.own_missed.load(std::memory_order_relaxed), 0u)  // relaxed: after the join
      << "a thread did not find a record it had just inserted";
  const CacheStats stats = cache->stats();
  EXPECT_EQ(stats.records, inserted);
  EXPECT_EQ(stats.records_lost, 0u);
  const Octree& tree = cache->global();
  EXPECT_EQ(tree.records_reserved(), inserted);
  EXPECT_EQ(tree.records_reachable(), inserted);

  uint64_t torn = 0, unfound = 0, visited = 0, shrunk = 0;
  tree.for_each_record([&](uint32_t id) {
    ++visited;
    Record r = tree.record(id);
    const bool matches = record_checksum(r) == tree.stored_checksum(id);
    if (stores == Stores::clamped) {
      // The checksum covers the radius as inserted: a mismatch is a radius a clamp shrank
      // since, never below the floor nor above what any record was given.
      EXPECT_GE(r.radius, kClampedShape.least_radius);
      EXPECT_LE(r.radius, kClampedShape.largest_radius);
      if (!matches) ++shrunk;
    } else if (!matches) {
      ++torn;
    }
    Vec3 e;
    if (!cache->lookup(r.position, r.normal, 0, e) || !close_to(e, r.irradiance)) {
      ++unfound;
      ADD_FAILURE() << "record " << id << " at (" << r.position.x << ", " << r.position.y << ", " << r.position.z
                    << ") radius " << r.radius << " gives (" << e.x << ", " << e.y << ", " << e.z << ") not ("
                    << r.irradiance.x << ", " << r.irradiance.y << ", " << r.irradiance.z << ")";
    }
  });
  EXPECT_EQ(visited, inserted);
  // LW's shrinks happen in each thread's own tree, and the merge stores the shrunk radius
  // (no race there, nothing for the checksum to show).
  if (stores == Stores::clamped && variant != CacheVariant::lw) {
    EXPECT_GT(shrunk, 0u) << "no clamp shrank a published radius: the race went untested";
  }
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(unfound, 0u);
}

// 50,000 records a configuration, split among its threads: 9 configurations in about 5 s on 2
// cores (the suite's budget is 30 s); the soak (ICRENDER_SOAK_SECONDS, 30 s in CI) runs longer.
const uint32_t kPerThreadTotal = uint32_t(50000 * env_number("ICRENDER_STRESS_SCALE", 1));

class SharedCacheStress : public ::testing::TestWithParam<std::tuple<CacheVariant, int>> {};

TEST_P(SharedCacheStress, NothingLostNothingTorn) {
  const auto [variant, threads] = GetParam();
  check_variant(variant, threads, std::max<uint32_t>(200, kPerThreadTotal / uint32_t(threads)));
}

INSTANTIATE_TEST_SUITE_P(Variants, SharedCacheStress,
                         ::testing::Combine(::testing::Values(CacheVariant::wf, CacheVariant::lck, CacheVariant::lw),
                                            ::testing::Values(2, 8, 64)),
                         [](const auto& info) {
                           return std::string(variant_name(std::get<0>(info.param))) + "_" +
                                  std::to_string(std::get<1>(info.param)) + "threads";
                         });

// Neighbour clamping shrinks published radii while other threads look them up and clamp
// them too: every radius read stays a valid one, nothing is lost, each thread still finds its
// own records (under ThreadSanitizer: the shrinks are atomic).
class ClampedCacheStress : public ::testing::TestWithParam<CacheVariant> {};

TEST_P(ClampedCacheStress, NothingLostRadiiValid) {
  // A fixed 5,000 records, not scaled: each insert reads every record within its large radius.
  constexpr int kThreads = 8;
  check_variant(GetParam(), kThreads, 5000 / kThreads, 0, Stores::clamped);
}

INSTANTIATE_TEST_SUITE_P(Variants, ClampedCacheStress,
                         ::testing::Values(CacheVariant::wf, CacheVariant::lck, CacheVariant::lw),
                         [](const auto& info) { return std::string(variant_name(info.param)); });

TEST(SharedCacheSoak, WaitFreeAt64Threads) {
  const double seconds = env_number("ICRENDER_SOAK_SECONDS", 0);
  if (seconds <= 0) GTEST_SKIP() << "set ICRENDER_SOAK_SECONDS to run the 64-thread soak";
  check_variant(CacheVariant::wf, 64, 0, seconds);
}

TEST(TraCache, RefusesMoreThanOneThread) {
  CacheConfig config;
  config.lo = Vec3(0);
  config.hi = Vec3(1);
  config.threads = 2;
  EXPECT_ANY_THROW(make_cache(CacheVariant::tra, config));
}

}  // namespace
}  // namespace icr
