/*
 * cache.h: the one interface behind which the four access variants sit.
 *   tra  single-threaded, no access control (refuses more than one thread)
 *   lck  one tbb::mutex around every lookup and insert
 *   lw   a global cache read by all, one local cache per thread written by it, merged at end_frame()
 *   wf   one shared wait-free octree (octree.h)
 * All variants store records in the same Octree and weigh them with the same functions
 * (weights.h); they differ only in how threads reach the records.
 *
 * Deterministic renders (tasks/deterministic_pass.h) use the cache differently: during a pass
 * they only read it (accumulate), and between passes one thread publishes the pass's records
 * in a fixed order (publish). Every variant then holds the same records in the same layout.
 */
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "cache/octree.h"
#include "core/defaults.h"

namespace icr {

enum class CacheVariant { tra, lck, lw, wf };
CacheVariant parse_cache_variant(const std::string& name);  // throws InputError naming the name
const char* variant_name(CacheVariant v);
// The most threads a variant runs on: 1 for the traditional cache, 0 (any) for the others.
int max_threads(CacheVariant v);
// Refuses more threads than max_threads(v): "<context>the traditional cache is single-threaded;
// <fix>" (context names the option or is empty, fix says what to do instead).
void check_threads(CacheVariant v, int threads, const std::string& context, const std::string& fix);

struct CacheConfig {
  Vec3 lo, hi;                  // the region records may occupy
  float accuracy = kDefaultAccuracy;  // Ward's a
  size_t max_bytes = kDefaultCacheBytes;
  int threads = 1;
};

struct CacheStats {
  uint64_t records = 0;         // records held (after merging, for LW)
  uint64_t records_inserted = 0;
  uint64_t records_lost = 0;    // inserted but unreachable: must be 0
  size_t cache_bytes = 0;
  double lock_wait_s = 0;       // LCK
  double merge_s = 0;           // LW
  uint64_t cas_races = 0;       // WF (and any variant over the shared octree)
  std::vector<uint64_t> records_per_thread;  // LW
};

class IrradianceCache {
 public:
  virtual ~IrradianceCache() = default;
  virtual CacheVariant variant() const = 0;
  // Interpolated irradiance at (x, n) for bounce level `level`; false on a miss.
  virtual bool lookup(Vec3 x, Vec3 n, uint32_t level, Vec3& irradiance) = 0;
  // Stores a record (its influence radius is the accuracy times record.radius).
  virtual void insert(const Record& record) = 0;
  // Adds the weighted sum of the globally visible records at (x, n) to `sum` (deterministic
  // passes: the shared cache is read-only while they run, and they add their tile's own records).
  virtual void accumulate(Vec3 x, Vec3 n, uint32_t level, IrradianceSum& sum) = 0;
  // Fills `out` afresh with every record a lookup of `level` anywhere in the ball (centre,
  // reach) could use, tiered as this variant's lookup reads its stores (candidates.h). One
  // read of the cache, guarded as a lookup is: the set's lookups then need no access at all.
  virtual void gather(Vec3 centre, float reach, uint32_t level, CandidateSet& out) = 0;
  // Stores a record where every thread sees it at once; called with no lookup or insert in
  // flight, from one thread (the end of a deterministic pass, loading a cache file).
  virtual void publish(const Record& record) { insert(record); }
  // insert() and publish() after neighbour clamping (neighbour_clamp.h): the record's radius is
  // clamped by the records it will sit among, and theirs by it, in the store it goes to (LW:
  // its thread's local cache, the global one read but left as it is).
  virtual void insert_clamped(Record& record, const RadiusFloor& floor) = 0;
  virtual void publish_clamped(Record& record, const RadiusFloor& floor) = 0;
  // Called between frames, with no lookup or insert in flight.
  virtual void end_frame() {}
  // Every record the cache holds (globally visible ones; call after end_frame()).
  virtual const Octree& global() const = 0;
  virtual CacheStats stats() const = 0;
};

std::unique_ptr<IrradianceCache> make_cache(CacheVariant variant, const CacheConfig& config);

// The per-variant factories (one file each).
std::unique_ptr<IrradianceCache> make_tra_cache(const CacheConfig& config);
std::unique_ptr<IrradianceCache> make_lck_cache(const CacheConfig& config);
std::unique_ptr<IrradianceCache> make_lw_cache(const CacheConfig& config);
std::unique_ptr<IrradianceCache> make_wf_cache(const CacheConfig& config);

// Counts records of an octree that an insert reached but no walk can find (0 unless broken).
uint64_t lost_records(const Octree& tree);

}  // namespace icr
