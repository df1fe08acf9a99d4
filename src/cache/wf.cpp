/*
 * wf.cpp: WF, the wait-free shared cache: every thread reads and writes one Octree with no
 * lock (the protocol is in octree.h). CAS races are counted per thread and summed.
 */
#include <tbb/enumerable_thread_specific.h>

#include "cache/octree_cache.h"

namespace icr {
namespace {

struct WfAccess {
  struct Guard {};
  tbb::enumerable_thread_specific<OctreeCounters> counters_;
  Guard guard() const { return {}; }
  OctreeCounters& counters() { return counters_.local(); }
  void add_stats(CacheStats& s) const {
    for (const OctreeCounters& c : counters_) s.cas_races += c.cas_races;
  }
};

}  // namespace

std::unique_ptr<IrradianceCache> make_wf_cache(const CacheConfig& c) {
  return std::make_unique<OctreeCache<WfAccess>>(CacheVariant::wf, c);
}

}  // namespace icr
