/*
 * tra.cpp: TRA, the classic single-threaded cache: the octree with no access control.
 * Only one thread may use it; make_tra_cache refuses a configuration of more threads.
 */
#include "cache/octree_cache.h"
#include "core/error.h"

namespace icr {
namespace {

struct TraAccess {
  struct Guard {};
  OctreeCounters counters_;
  Guard guard() const { return {}; }
  OctreeCounters& counters() { return counters_; }
  void add_stats(CacheStats& s) const { s.cas_races = counters_.cas_races; }
};

}  // namespace

std::unique_ptr<IrradianceCache> make_tra_cache(const CacheConfig& c) {
  check_threads(CacheVariant::tra, c.threads, "", "use one thread or another variant");
  return std::make_unique<OctreeCache<TraAccess>>(CacheVariant::tra, c);
}

}  // namespace icr
