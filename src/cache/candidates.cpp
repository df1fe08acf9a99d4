/*
 * candidates.cpp: see candidates.h.
 */
#include "cache/candidates.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace icr {

void CandidateSet::reset(Vec3 centre, float reach, uint32_t level, float accuracy) {
  centre_ = centre;
  reach_ = reach;
  level_ = level;
  accuracy_ = accuracy;
  valid_ = true;
  records_.clear();
  geometry_.reset(accuracy);
  tier_ends_.clear();
}

void CandidateSet::weigh(Vec3 x, Vec3 n) const {
  weights_.resize(geometry_.padded_size());
  geometry_.weights(x, n, weights_.data());
}

// In index order, as the scalar loop summed, so the sum's bits do not depend on the weighing's
// width. Branch-free: every record's contribution is computed and kept only where its weight is
// positive (a select, not an add of zero, so even the sign of a zero sum is the scalar loop's);
// which records are valid varies from lookup to lookup, and a branch on it mispredicts.
void CandidateSet::accumulate_range(size_t begin, size_t end, Vec3 x, Vec3 n, IrradianceSum& sum) const {
#if defined(__SSE2__)
  __m128 total = _mm_setr_ps(sum.weighted.x, sum.weighted.y, sum.weighted.z, sum.weight);
  for (size_t i = begin; i < end; ++i) {
    const float w = weights_[i];
    const Record& r = records_[i];
    const Vec3 e = extrapolate(x, n, r.position, r.normal, r.irradiance, r.rot_grad, r.trans_grad);
    const __m128 term = _mm_setr_ps(e.x * w, e.y * w, e.z * w, w);
    const __m128 keep = _mm_cmpgt_ps(_mm_set1_ps(w), _mm_setzero_ps());
    total = _mm_or_ps(_mm_and_ps(keep, _mm_add_ps(total, term)), _mm_andnot_ps(keep, total));
  }
  alignas(16) float out[4];
  _mm_store_ps(out, total);
  sum.weighted = Vec3(out[0], out[1], out[2]);
  sum.weight = out[3];
#else
  for (size_t i = begin; i < end; ++i) {
    const float w = weights_[i];
    if (w == 0) continue;
    const Record& r = records_[i];
    add_weighted_record(x, n, r.position, r.normal, w, r.irradiance, r.rot_grad, r.trans_grad, sum);
  }
#endif
}

const Record* CandidateSet::anchor_in(size_t begin, size_t end) const {
  const Record* anchor = nullptr;
  float most = 0;
  for (size_t i = begin; i < end; ++i) {
    if (weights_[i] <= 0) continue;
    const float error = 1.0f / (weights_[i] + 1.0f / accuracy_);
    const float margin = (accuracy_ - error) * records_[i].radius;
    if (margin > most) {
      most = margin;
      anchor = &records_[i];
    }
  }
  return anchor;
}

bool CandidateSet::interpolate(Vec3 x, Vec3 n, Vec3& irradiance, const Record** anchor) const {
  weigh(x, n);
  size_t begin = 0;
  for (size_t end : tier_ends_) {
    IrradianceSum sum;
    accumulate_range(begin, end, x, n, sum);
    if (sum.found()) {
      irradiance = sum.estimate();
      if (anchor) *anchor = anchor_in(begin, end);
      return true;
    }
    begin = end;
  }
  if (anchor) *anchor = nullptr;
  return false;
}

void CandidateSet::accumulate(Vec3 x, Vec3 n, IrradianceSum& sum, const Record** anchor) const {
  weigh(x, n);
  accumulate_range(0, records_.size(), x, n, sum);
  if (anchor) *anchor = anchor_in(0, records_.size());
}

}  // namespace icr
