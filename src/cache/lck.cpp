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
#include <mutex>

#include <oneapi/tbb/mutex.h>
#include <tbb/enumerable_thread_specific.h>

#include "cache/octree_cache.h"

namespace icr {
namespace {

struct LckAccess {
  tbb::mutex mutex_;
  tbb::enumerable_thread_specific<double> wait_seconds_{0.0};
  OctreeCounters counters_;  // guarded by mutex_: only inserts, which hold it, touch it

  std::unique_lock<tbb::mutex> guard() {
    std::unique_lock<tbb::mutex> lock(mutex_, std::try_to_lock);
    if (lock.owns_lock()) return lock;
    const auto start = std::chrono::steady_clock::now();
    lock.lock();
    wait_seconds_.local() += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return lock;
  }
  OctreeCounters& counters() { return counters_; }
  void add_stats(CacheStats& s) const {
    for (double w : wait_seconds_) s.lock_wait_s += w;
    s.cas_races = counters_.cas_races;
  }
};

}  // namespace

std::unique_ptr<IrradianceCache> make_lck_cache(const CacheConfig& c) {
  return std::make_unique<OctreeCache<LckAccess>>(CacheVariant::lck, c);
}

}  // namespace icr
