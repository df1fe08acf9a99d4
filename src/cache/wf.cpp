/*
 * wf.cpp: WF, the wait-free shared cache: every thread reads and writes one Octree with no
 * lock (the protocol is in octree.h). CAS races are counted per thread and summed.
 */
#include <tbb/enumerable_thread_specific.h>

#include "cache/cache.h"

namespace icr {
namespace {

class WfCache final : public IrradianceCache {
 public:
  explicit WfCache(const CacheConfig& c) : tree_(c.lo, c.hi, c.max_bytes), accuracy_(c.accuracy) {}
  CacheVariant variant() const override { return CacheVariant::wf; }
  bool lookup(Vec3 x, Vec3 n, uint32_t level, Vec3& e) override { return tree_.interpolate(x, n, level, accuracy_, e); }
  void insert(const Record& r, float influence) override { tree_.insert(r, influence, counters_.local()); }
  const Octree& global() const override { return tree_; }
  CacheStats stats() const override {
    CacheStats s;
    s.records = s.records_inserted = tree_.records_reserved();
    s.records_lost = lost_records(tree_);
    s.cache_bytes = tree_.bytes();
    for (const auto& c : counters_) s.cas_races += c.cas_races;
    return s;
  }

 private:
  Octree tree_;
  float accuracy_;
  tbb::enumerable_thread_specific<OctreeCounters> counters_;
};

}  // namespace

std::unique_ptr<IrradianceCache> make_wf_cache(const CacheConfig& c) { return std::make_unique<WfCache>(c); }

}  // namespace icr
