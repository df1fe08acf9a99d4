/*
 * tra.cpp: TRA, the classic single-threaded cache: the octree with no access control.
 * Only one thread may use it; the renderer refuses --threads > 1 with --cache tra.
 */
#include "cache/cache.h"
#include "scene/error.h"

namespace icr {
namespace {

class TraCache final : public IrradianceCache {
 public:
  explicit TraCache(const CacheConfig& c) : tree_(c.lo, c.hi, c.max_bytes), accuracy_(c.accuracy) {}
  CacheVariant variant() const override { return CacheVariant::tra; }
  bool lookup(Vec3 x, Vec3 n, uint32_t level, Vec3& e) override { return tree_.interpolate(x, n, level, accuracy_, e); }
  void insert(const Record& r, float influence) override { tree_.insert(r, influence, counters_); }
  const Octree& global() const override { return tree_; }
  CacheStats stats() const override {
    CacheStats s;
    s.records = s.records_inserted = tree_.records_reserved();
    s.records_lost = lost_records(tree_);
    s.cache_bytes = tree_.bytes();
    s.cas_races = counters_.cas_races;
    return s;
  }

 private:
  Octree tree_;
  float accuracy_;
  OctreeCounters counters_;
};

}  // namespace

std::unique_ptr<IrradianceCache> make_tra_cache(const CacheConfig& c) {
  if (c.threads != 1) fail("--cache tra: the traditional cache is single-threaded; use --threads 1 or another variant");
  return std::make_unique<TraCache>(c);
}

}  // namespace icr
