/*
 * record_weights.h: Ward's validity and weight (weights.h) for a short list of records at once.
 * RecordGeometry holds what the test reads, structure-of-arrays and padded to a multiple of
 * kLanes with records that are never valid, so that weights() tests kLanes records a step
 * (SSE: the two square roots and two divisions of four records overlap instead of chaining).
 *
 * Every lane computes exactly the scalar operations of beyond_reach and valid_weight, in their
 * order, and SSE's sqrt, division, min and max round as the scalar ones do: the weights are the
 * same bits (test_weights checks it), so a lookup through a list hits, misses and sums
 * as a scalar loop over the same records.
 */
#pragma once
#include <cstddef>
#include <vector>

#include "core/math.h"

namespace icr {

class RecordGeometry {
 public:
  static constexpr size_t kLanes = 4;

  // Empties the list, for lookups of accuracy a.
  void reset(float accuracy);
  void add(Vec3 position, Vec3 normal, float radius);
  size_t size() const { return size_; }
  size_t padded_size() const { return px_.size(); }

  // w[i] for every record i < padded_size(): its weight at (x, n), 0 where it is not valid
  // (beyond a R_i, normal too different, or in front of x).
  void weights(Vec3 x, Vec3 n, float* w) const;
  // The same, one record at a time through weights.h (the reference weights() must equal).
  void weights_scalar(Vec3 x, Vec3 n, float* w) const;

 private:
  float accuracy_ = 1;
  size_t size_ = 0;
  // Padding lanes: radius 0, so beyond_reach's test rejects them at any point.
  std::vector<float> px_, py_, pz_, nx_, ny_, nz_, radius_;
  std::vector<float> reach2_;  // (a a) R_i R_i, as beyond_reach computes it
};

}  // namespace icr
