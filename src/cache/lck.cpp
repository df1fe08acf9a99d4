/*
 * lck.cpp: LCK, the octree under one lock taken for every lookup and every insert.
 *
 * The lock is tbb::mutex: it spins briefly and then parks the waiting thread. The critical
 * sections are short (a lookup is microseconds), which favours spinning, but renders may run
 * more threads than cores, and a pure spin lock (tbb::spin_mutex) would then burn the time
 * slices of a preempted holder. Waiting time is measured only when try_lock fails, so an
 * uncontended acquire costs no clock reads.
 */
#include <chrono>

#include <tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/mutex.h>

#include "cache/cache.h"

namespace icr {
namespace {

class LckCache final : public IrradianceCache {
 public:
  explicit LckCache(const CacheConfig& c) : tree_(c.lo, c.hi, c.max_bytes), accuracy_(c.accuracy) {}
  CacheVariant variant() const override { return CacheVariant::lck; }
  bool lookup(Vec3 x, Vec3 n, uint32_t level, Vec3& e) override {
    acquire();
    const bool found = tree_.interpolate(x, n, level, accuracy_, e);
    mutex_.unlock();
    return found;
  }
  void insert(const Record& r, float influence) override {
    acquire();
    tree_.insert(r, influence, counters_);
    mutex_.unlock();
  }
  const Octree& global() const override { return tree_; }
  CacheStats stats() const override {
    CacheStats s;
    s.records = s.records_inserted = tree_.records_reserved();
    s.records_lost = lost_records(tree_);
    s.cache_bytes = tree_.bytes();
    for (double w : wait_seconds_) s.lock_wait_s += w;
    return s;
  }

 private:
  void acquire() {
    if (mutex_.try_lock()) return;
    const auto start = std::chrono::steady_clock::now();
    mutex_.lock();
    wait_seconds_.local() += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  Octree tree_;
  float accuracy_;
  OctreeCounters counters_;  // guarded by mutex_
  tbb::mutex mutex_;
  tbb::enumerable_thread_specific<double> wait_seconds_{0.0};
};

}  // namespace

std::unique_ptr<IrradianceCache> make_lck_cache(const CacheConfig& c) { return std::make_unique<LckCache>(c); }

}  // namespace icr
