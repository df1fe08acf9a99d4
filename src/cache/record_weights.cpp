/*
 * record_weights.cpp: see record_weights.h.
 */
#include "cache/record_weights.h"

#include "cache/weights.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace icr {

void RecordGeometry::reset(float accuracy) {
  accuracy_ = accuracy;
  size_ = 0;
  for (auto* v : {&px_, &py_, &pz_, &nx_, &ny_, &nz_, &radius_, &reach2_}) v->clear();
}

void RecordGeometry::add(Vec3 position, Vec3 normal, float radius) {
  // Overwrite the first padding lane, or open a new step of padding lanes.
  if (size_ == px_.size())
    for (size_t lane = 0; lane < kLanes; ++lane) {
      px_.push_back(0), py_.push_back(0), pz_.push_back(0);
      nx_.push_back(0), ny_.push_back(0), nz_.push_back(1);
      radius_.push_back(0), reach2_.push_back(0);
    }
  const size_t i = size_++;
  px_[i] = position.x, py_[i] = position.y, pz_[i] = position.z;
  nx_[i] = normal.x, ny_[i] = normal.y, nz_[i] = normal.z;
  radius_[i] = radius;
  reach2_[i] = accuracy_ * accuracy_ * radius * radius;
}

void RecordGeometry::weights_scalar(Vec3 x, Vec3 n, float* w) const {
  for (size_t i = 0; i < padded_size(); ++i)
    w[i] = lookup_weight(x, n, Vec3(px_[i], py_[i], pz_[i]), Vec3(nx_[i], ny_[i], nz_[i]), radius_[i], accuracy_);
}

#if defined(__SSE2__)
void RecordGeometry::weights(Vec3 x, Vec3 n, float* w) const {
  const __m128 zero = _mm_setzero_ps(), half = _mm_set1_ps(0.5f);
  const __m128 a = _mm_set1_ps(accuracy_), inv_a = _mm_set1_ps(1.0f / accuracy_);
  const __m128 xx = _mm_set1_ps(x.x), xy = _mm_set1_ps(x.y), xz = _mm_set1_ps(x.z);
  const __m128 nnx = _mm_set1_ps(n.x), nny = _mm_set1_ps(n.y), nnz = _mm_set1_ps(n.z);
  for (size_t i = 0; i < padded_size(); i += kLanes) {
    const __m128 ix = _mm_loadu_ps(&px_[i]), iy = _mm_loadu_ps(&py_[i]), iz = _mm_loadu_ps(&pz_[i]);
    const __m128 jx = _mm_loadu_ps(&nx_[i]), jy = _mm_loadu_ps(&ny_[i]), jz = _mm_loadu_ps(&nz_[i]);
    const __m128 radius = _mm_loadu_ps(&radius_[i]);
    // d = x - x_i; beyond_reach: d . d >= (a a) R R.
    const __m128 dx = _mm_sub_ps(xx, ix), dy = _mm_sub_ps(xy, iy), dz = _mm_sub_ps(xz, iz);
    const __m128 dd = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const __m128 within = _mm_cmplt_ps(dd, _mm_loadu_ps(&reach2_[i]));
    // ward_error: |d| / R + sqrt(max(0, 1 - n . n_i)), the cosine term 0 below 1e-6.
    const __m128 nn = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nnx, jx), _mm_mul_ps(nny, jy)), _mm_mul_ps(nnz, jz));
    __m128 cos_term = _mm_max_ps(_mm_sub_ps(_mm_set1_ps(1.0f), nn), zero);
    cos_term = _mm_and_ps(cos_term, _mm_cmpge_ps(cos_term, _mm_set1_ps(1e-6f)));
    const __m128 error = _mm_add_ps(_mm_div_ps(_mm_sqrt_ps(dd), radius), _mm_sqrt_ps(cos_term));
    // record_in_front: d . ((n + n_i) / 2) < -0.05 R.
    const __m128 mx = _mm_mul_ps(_mm_add_ps(nnx, jx), half), my = _mm_mul_ps(_mm_add_ps(nny, jy), half),
                 mz = _mm_mul_ps(_mm_add_ps(nnz, jz), half);
    const __m128 front_dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, mx), _mm_mul_ps(dy, my)), _mm_mul_ps(dz, mz));
    const __m128 in_front = _mm_cmplt_ps(front_dot, _mm_mul_ps(_mm_set1_ps(-0.05f), radius));
    // record_weight: 1 / max(e, 1e-6) - 1 / a where e < a; then only positive weights.
    const __m128 weight = _mm_sub_ps(_mm_div_ps(_mm_set1_ps(1.0f), _mm_max_ps(error, _mm_set1_ps(1e-6f))), inv_a);
    const __m128 valid = _mm_andnot_ps(in_front, _mm_and_ps(within, _mm_cmplt_ps(error, a)));
    _mm_storeu_ps(&w[i], _mm_and_ps(_mm_and_ps(weight, valid), _mm_cmpgt_ps(weight, zero)));
  }
}
#else
void RecordGeometry::weights(Vec3 x, Vec3 n, float* w) const { weights_scalar(x, n, w); }
#endif

}  // namespace icr
