/*
 * octree_cache.h: the shared core of the variants that keep every record in one Octree
 * (tra, lck, wf). They differ only in their Access policy, which each variant's file
 * defines:
 *   Guard guard() const      held around every lookup and insert (a no-op, or a lock)
 *   OctreeCounters& counters()   where this thread's insert counts its CAS races
 *   void add_stats(CacheStats&) const   the policy's own overhead (lock wait, summed counters)
 * LW keeps one octree per thread besides the global one and so stands on its own (lw.cpp).
 */
#pragma once
#include "cache/cache.h"

namespace icr {

// Counters that any cache over an octree reports.
inline CacheStats octree_stats(const Octree& tree) {
  CacheStats s;
  s.records = s.records_inserted = tree.records_reserved();
  s.records_lost = lost_records(tree);
  s.cache_bytes = tree.bytes();
  return s;
}

template <class Access>
class OctreeCache final : public IrradianceCache {
 public:
  OctreeCache(CacheVariant variant, const CacheConfig& c)
      : variant_(variant), tree_(c.lo, c.hi, c.max_bytes, c.accuracy) {}
  CacheVariant variant() const override { return variant_; }
  bool lookup(Vec3 x, Vec3 n, uint32_t level, Vec3& e) override {
    [[maybe_unused]] const auto guard = access_.guard();  // held for the call: a no-op, or the lock
    return tree_.interpolate(x, n, level, e);
  }
  void accumulate(Vec3 x, Vec3 n, uint32_t level, IrradianceSum& sum) override {
    [[maybe_unused]] const auto guard = access_.guard();  // held for the call: a no-op, or the lock
    tree_.accumulate(x, n, level, sum);
  }
  void gather(Vec3 centre, float reach, uint32_t level, CandidateSet& out) override {
    out.reset(centre, reach, level, tree_.accuracy());
    {
      [[maybe_unused]] const auto guard = access_.guard();  // held for the read: a no-op, or the lock
      tree_.gather(centre, reach, level, out);
    }
    out.end_tier();
  }
  void insert(const Record& r) override {
    [[maybe_unused]] const auto guard = access_.guard();  // held for the call: a no-op, or the lock
    tree_.insert(r, access_.counters());
  }
  void insert_clamped(Record& r, const RadiusFloor& floor) override {
    [[maybe_unused]] const auto guard = access_.guard();  // held for both steps: a no-op, or the lock
    tree_.clamp_neighbours(r, floor, true);
    tree_.insert(r, access_.counters());
  }
  void publish_clamped(Record& r, const RadiusFloor& floor) override { insert_clamped(r, floor); }
  const Octree& global() const override { return tree_; }
  CacheStats stats() const override {
    CacheStats s = octree_stats(tree_);
    access_.add_stats(s);
    return s;
  }

 private:
  CacheVariant variant_;
  Octree tree_;
  mutable Access access_;
};

}  // namespace icr
