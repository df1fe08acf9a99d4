/*
 * bench_cache.cpp: Google Benchmark microbenchmarks of the cache variants: lookups/s and
 * inserts/s at 1 to 8 threads (TRA at 1 only), and memory per record. Run:
 *   build/perf/bench_cache [--benchmark_filter=...]
 * Records are synthetic (unit cube, radii like a rendered scene's); lookups hit a cache
 * pre-filled with 200,000 records, as in the final pass of a render.
 */
#include <benchmark/benchmark.h>

#include <memory>
#include <mutex>

#include "cache/cache.h"
#include "core/rng.h"

namespace {
using namespace icr;

Record synthetic_record(uint32_t stream, uint32_t i) {
  Rng rng(stream, i, 0xbe4c);
  Record r;
  r.position = {rng.uniform(), rng.uniform(), rng.uniform()};
  r.normal = normalize(Vec3(rng.uniform() - 0.5f, 1.0f, rng.uniform() - 0.5f));
  r.irradiance = Vec3(1.0f);
  r.radius = 0.01f + 0.04f * rng.uniform();
  return r;
}

CacheConfig config_for(int threads) {
  CacheConfig c;
  c.lo = Vec3(0);
  c.hi = Vec3(1);
  c.accuracy = 0.25f;
  c.threads = threads;
  return c;
}

// One pre-filled cache per variant, shared by every thread count's lookup benchmark.
IrradianceCache& filled_cache(CacheVariant v) {
  static std::mutex guard;
  static std::unique_ptr<IrradianceCache> caches[4];
  std::lock_guard<std::mutex> lock(guard);
  auto& cache = caches[int(v)];
  if (!cache) {
    cache = make_cache(v, config_for(v == CacheVariant::tra ? 1 : 64));
    for (uint32_t i = 0; i < 200000; ++i) {
      const Record r = synthetic_record(0, i);
      cache->insert(r);
    }
    cache->end_frame();
  }
  return *cache;
}

void BM_Lookup(benchmark::State& state, CacheVariant v) {
  IrradianceCache& cache = filled_cache(v);
  Rng rng(uint32_t(state.thread_index()) + 7);
  uint64_t hits = 0;
  for (auto _ : state) {
    Vec3 e;
    hits += cache.lookup({rng.uniform(), rng.uniform(), rng.uniform()}, Vec3(0, 1, 0), 0, e);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_share"] = benchmark::Counter(double(hits) / double(std::max<int64_t>(1, state.iterations())),
                                                   benchmark::Counter::kAvgThreads);
}

std::unique_ptr<IrradianceCache> insert_cache;

void BM_Insert(benchmark::State& state, CacheVariant v) {
  if (state.thread_index() == 0) insert_cache = make_cache(v, config_for(state.threads()));
  uint32_t i = 0;
  for (auto _ : state) {
    const Record r = synthetic_record(uint32_t(state.thread_index()) + 1, i++);
    insert_cache->insert(r);
  }
  state.SetItemsProcessed(state.iterations());
  if (state.thread_index() == 0) {
    state.counters["bytes_per_record"] =
        double(insert_cache->stats().cache_bytes) / double(std::max<uint64_t>(1, insert_cache->stats().records));
  }
}

void BM_MemoryPerRecord(benchmark::State& state, CacheVariant v) {
  for (auto _ : state) benchmark::DoNotOptimize(filled_cache(v).stats());
  const CacheStats s = filled_cache(v).stats();
  state.counters["records"] = double(s.records);
  state.counters["cache_bytes"] = double(s.cache_bytes);
  state.counters["bytes_per_record"] = double(s.cache_bytes) / double(s.records);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Lookup, tra, CacheVariant::tra)->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_Lookup, lck, CacheVariant::lck)->ThreadRange(1, 8)->UseRealTime();
BENCHMARK_CAPTURE(BM_Lookup, lw, CacheVariant::lw)->ThreadRange(1, 8)->UseRealTime();
BENCHMARK_CAPTURE(BM_Lookup, wf, CacheVariant::wf)->ThreadRange(1, 8)->UseRealTime();
BENCHMARK_CAPTURE(BM_Insert, tra, CacheVariant::tra)->Threads(1)->UseRealTime()->Iterations(100000);
BENCHMARK_CAPTURE(BM_Insert, lck, CacheVariant::lck)->ThreadRange(1, 8)->UseRealTime()->Iterations(100000);
BENCHMARK_CAPTURE(BM_Insert, lw, CacheVariant::lw)->ThreadRange(1, 8)->UseRealTime()->Iterations(100000);
BENCHMARK_CAPTURE(BM_Insert, wf, CacheVariant::wf)->ThreadRange(1, 8)->UseRealTime()->Iterations(100000);
BENCHMARK_CAPTURE(BM_MemoryPerRecord, tra, CacheVariant::tra)->Iterations(1);
BENCHMARK_CAPTURE(BM_MemoryPerRecord, wf, CacheVariant::wf)->Iterations(1);
BENCHMARK_MAIN();
