/*
 * candidates.h: the records that may be valid anywhere in a small ball, copied out of a cache
 * once, so that the many lookups inside the ball (the camera samples of a few neighbouring
 * pixels) each scan a short list instead of walking the octree.
 *
 * A lookup at x inside the ball (|x - centre| <= reach) over the set answers as the cache's own
 * lookup at x does: every record whose sphere of validity reaches the ball is in the set, and
 * each lookup still applies the whole validity test (weights.h) at its own point and normal.
 * Hit or miss is therefore exactly the cache's; only the order of the weighted sum differs
 * (record index order instead of octree order), so estimates agree to rounding.
 *
 * Layout: the validity test reads positions, normals and radii structure-of-arrays, four
 * records a step (record_weights.h: the same bits as weights.h's scalar test); only the valid
 * records' irradiance and gradients are read after it, from the copied records.
 *
 * Tiers keep LW's rule (the global cache first, the thread's own records only where the global
 * one has none valid): interpolate() answers from the first tier that has a valid record;
 * accumulate() sums every tier, as a deterministic pass's lookup sums its stores.
 *
 * Parameters: centre and reach of the ball, the bounce level, Ward's accuracy a.
 */
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cache/record.h"
#include "cache/record_weights.h"
#include "cache/weights.h"

namespace icr {

class CandidateSet {
 public:
  // Empties the set and makes it cover the ball (centre, reach) at one bounce level.
  void reset(Vec3 centre, float reach, uint32_t level, float accuracy);
  // Stale (a record was just added to the cache): the next lookup gathers afresh.
  void invalidate() { valid_ = false; }
  // Whether a lookup at x of `level` may be answered from the set.
  bool covers(Vec3 x, uint32_t level) const {
    const Vec3 d = x - centre_;
    return valid_ && level == level_ && dot(d, d) <= reach_ * reach_;
  }
  size_t size() const { return records_.size(); }

  // Filling (the cache's gather): records of the current tier, then end_tier().
  void add(const Record& record) {
    records_.push_back(record);
    geometry_.add(record.position, record.normal, record.radius);
  }
  void end_tier() { tier_ends_.push_back(records_.size()); }
  // Scratch for the record indices a gather collects before copying them (kept to reuse its memory).
  std::vector<uint32_t>& gather_scratch() { return scratch_; }

  // `anchor` (optional): set to the valid record at (x, n) (of the tier that answered) whose
  // validity reaches farthest beyond x, (a - e_i) R_i, or null where none is valid.
  bool interpolate(Vec3 x, Vec3 n, Vec3& irradiance, const Record** anchor = nullptr) const;
  void accumulate(Vec3 x, Vec3 n, IrradianceSum& sum, const Record** anchor = nullptr) const;

 private:
  // The weights of every record at (x, n) into weights_ (0 where not valid).
  void weigh(Vec3 x, Vec3 n) const;
  void accumulate_range(size_t begin, size_t end, Vec3 x, Vec3 n, IrradianceSum& sum) const;
  // The valid record in [begin, end) of largest (a - e_i) R_i (the first of equals), null where none is valid.
  const Record* anchor_in(size_t begin, size_t end) const;

  Vec3 centre_{0};
  float reach_ = 0;
  float accuracy_ = 1;
  uint32_t level_ = 0;
  bool valid_ = false;
  std::vector<Record> records_;     // what the valid ones contribute (irradiance, gradients)
  RecordGeometry geometry_;         // what decides validity, structure-of-arrays
  std::vector<size_t> tier_ends_;
  std::vector<uint32_t> scratch_;
  mutable std::vector<float> weights_;  // the last weigh()'s, per record (the set is one thread's)
};

}  // namespace icr
