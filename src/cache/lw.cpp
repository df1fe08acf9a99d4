/*
 * lw.cpp: LW, local write. Every thread reads the global cache and its own local cache, and
 * writes only its local cache (a tbb::enumerable_thread_specific). end_frame() merges the
 * local caches into the global one, serially, between frames, and empties them. Within a
 * frame threads share nothing they compute, so LW computes more records than WF.
 */
#include <memory>

#include <tbb/enumerable_thread_specific.h>

#include "cache/cache.h"
#include "core/clock.h"

namespace icr {
namespace {

class LwCache final : public IrradianceCache {
 public:
  explicit LwCache(const CacheConfig& c)
      : config_(c), global_(make_octree()) {}
  CacheVariant variant() const override { return CacheVariant::lw; }

  bool lookup(Vec3 x, Vec3 n, uint32_t level, Vec3& e) override {
    // The global cache changes only in end_frame(), when no lookup runs, so reading it needs
    // no synchronisation; the local cache belongs to this thread alone.
    if (global_->interpolate(x, n, level, e)) return true;
    Local& local = locals_.local();
    return local.tree && local.tree->interpolate(x, n, level, e);
  }
  void accumulate(Vec3 x, Vec3 n, uint32_t level, IrradianceSum& sum) override {
    global_->accumulate(x, n, level, sum);  // read-only while any lookup runs (see lookup)
    const Local& local = locals_.local();
    if (local.tree) local.tree->accumulate(x, n, level, sum);
  }
  void gather(Vec3 centre, float reach, uint32_t level, CandidateSet& out) override {
    out.reset(centre, reach, level, config_.accuracy);
    global_->gather(centre, reach, level, out);  // read-only while any lookup runs (see lookup)
    out.end_tier();
    const Local& local = locals_.local();
    if (local.tree) local.tree->gather(centre, reach, level, out);
    out.end_tier();  // consulted only where the global tier has no valid record, as in lookup
  }
  // Straight into the global cache: the caller runs alone (cache.h).
  void publish(const Record& r) override {
    global_->insert(r, merge_counters_);
    ++merged_;
  }
  void insert(const Record& r) override {
    Local& local = locals_.local();
    if (!local.tree) local.tree = make_octree();
    local.tree->insert(r, local.counters);
    ++local.records_total;
  }
  // Clamped by the global records too (read-only during the frame: they stay as they are), and
  // both ways by the thread's own.
  void insert_clamped(Record& r, const RadiusFloor& floor) override {
    global_->clamp_neighbours(r, floor, false);
    Local& local = locals_.local();
    if (local.tree) local.tree->clamp_neighbours(r, floor, true);
    insert(r);
  }
  void publish_clamped(Record& r, const RadiusFloor& floor) override {
    global_->clamp_neighbours(r, floor, true);
    publish(r);
  }
  // The local records go in as they are: records of different threads never clamp each other.
  void end_frame() override {
    const auto start = Clock::now();
    peak_local_bytes_ = std::max(peak_local_bytes_, local_bytes());
    for (Local& local : locals_) {
      if (!local.tree) continue;
      local.tree->for_each_record([&](uint32_t id) { global_->insert(local.tree->record(id), merge_counters_); });
      merged_ += local.tree->records_reserved();
      local.tree.reset();
    }
    merge_seconds_ += seconds_since(start);
  }
  const Octree& global() const override { return *global_; }
  CacheStats stats() const override {
    CacheStats s;
    s.records = global_->records_reserved();
    s.records_inserted = merged_;
    s.records_lost = lost_records(*global_);
    // Global plus the most the local caches held at once: LW's memory grows with the threads.
    s.cache_bytes = global_->bytes() + std::max(peak_local_bytes_, local_bytes());
    s.merge_s = merge_seconds_;
    s.cas_races = merge_counters_.cas_races;
    for (const Local& local : locals_) {
      s.records_inserted += local.tree ? local.tree->records_reserved() : 0;
      s.records += local.tree ? local.tree->records_reserved() : 0;
      s.records_lost += local.tree ? lost_records(*local.tree) : 0;
      s.records_per_thread.push_back(local.records_total);
      s.cas_races += local.counters.cas_races;
    }
    return s;
  }

 private:
  std::unique_ptr<Octree> make_octree() const {
    return std::make_unique<Octree>(config_.lo, config_.hi, config_.max_bytes, config_.accuracy);
  }
  size_t local_bytes() const {
    size_t n = 0;
    for (const Local& local : locals_) n += local.tree ? local.tree->bytes() : 0;
    return n;
  }

  struct Local {
    std::unique_ptr<Octree> tree;
    uint64_t records_total = 0;
    OctreeCounters counters;
  };

  CacheConfig config_;
  std::unique_ptr<Octree> global_;
  tbb::enumerable_thread_specific<Local> locals_;
  OctreeCounters merge_counters_;  // end_frame() runs alone
  uint64_t merged_ = 0;
  double merge_seconds_ = 0;
  size_t peak_local_bytes_ = 0;
};

}  // namespace

std::unique_ptr<IrradianceCache> make_lw_cache(const CacheConfig& c) { return std::make_unique<LwCache>(c); }

}  // namespace icr
