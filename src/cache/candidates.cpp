/*
 * candidates.cpp: see candidates.h.
 */
#include "cache/candidates.h"

namespace icr {

void CandidateSet::reset(Vec3 centre, float reach, uint32_t level, float accuracy) {
  centre_ = centre;
  reach_ = reach;
  level_ = level;
  accuracy_ = accuracy;
  valid_ = true;
  records_.clear();
  tier_ends_.clear();
}

void CandidateSet::accumulate_range(size_t begin, size_t end, Vec3 x, Vec3 n, IrradianceSum& sum) const {
  for (size_t i = begin; i < end; ++i) {
    const Record& r = records_[i];
    if (beyond_reach(x, r.position, r.radius, accuracy_)) continue;  // the octree lookup's first test too
    add_valid_record(x, n, r.position, r.normal, r.radius, accuracy_, r.irradiance, r.rot_grad, r.trans_grad, sum);
  }
}

bool CandidateSet::interpolate(Vec3 x, Vec3 n, Vec3& irradiance) const {
  size_t begin = 0;
  for (size_t end : tier_ends_) {
    IrradianceSum sum;
    accumulate_range(begin, end, x, n, sum);
    if (sum.found()) {
      irradiance = sum.estimate();
      return true;
    }
    begin = end;
  }
  return false;
}

void CandidateSet::accumulate(Vec3 x, Vec3 n, IrradianceSum& sum) const {
  accumulate_range(0, records_.size(), x, n, sum);
}

}  // namespace icr
