/*
 * hessian.cpp: see hessian.h.
 *
 * The patch's curvature. Put the record's point at the origin, normal z, and a patch of area A
 * at y = d w (w a unit direction), facing the origin (normal -w). As the point moves to x in
 * the tangent plane, with v = y - x, the patch's projected solid angle is
 *     f(x) = A (v . z)(v . w) / |v|^4.
 * Its Hessian in x equals its Hessian in v. With P(v) = (v . z)(v . w) = v^T S v,
 * S = (z w^T + w z^T) / 2, and h(v) = |v|^-4:
 *     grad grad (P h) = 2 S h + 2 S v grad h^T + grad h (2 S v)^T + P grad grad h,
 *     grad h = -4 v / |v|^6,   grad grad h = -4 I / |v|^6 + 24 v v^T / |v|^8.
 * At x = 0 (v = d w, P = d^2 cos theta, S w = (z + cos theta w) / 2) the tangent block, where
 * z's components vanish, is (A cos theta / d^4) (16 u u^T - 4 I) with u the tangent part of w;
 * and f(0) = A cos theta / d^2, so H = (f(0) / d^2) (16 u u^T - 4 I). Directly overhead
 * (u = 0) this is -4 f(0) / d^2, the second derivative of A d^2 / (d^2 + s^2)^2.
 * Eigenvalues: -4 across u, 16 sin^2 theta - 4 along u.
 */
#include "gi/hessian.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/math.h"

namespace icr {
namespace {

// along * u u^T + across * (I - u u^T), u = (cos phi, sin phi) the unit azimuth.
Sym2 along_across(float phi, double along, double across) {
  const double c = std::cos(double(phi)), s = std::sin(double(phi));
  Sym2 m;
  m.xx = along * c * c + across * s * s;
  m.yy = along * s * s + across * c * c;
  m.xy = (along - across) * c * s;
  return m;
}

// Ward's split sphere (uniform radiance, every stratum at distance d) gives H_rel = 4.5 / d^2 I:
// the mean over a cosine-weighted hemisphere of the eigenvalues' magnitudes, (4 + 5) / 2, since
// sin^2 theta is uniform there and the mean of |16 s - 4| over [0, 1] is 5. R = d there.
constexpr double kSplitSphereCurvature = 4.5;

}  // namespace

double Sym2::largest_eigenvalue() const {
  const double mean = 0.5 * (xx + yy), half_gap = std::hypot(0.5 * (xx - yy), xy);
  return mean + half_gap;
}

Sym2 patch_curvature(float sin2, float phi) { return along_across(phi, 16.0 * sin2 - 4.0, -4.0); }

Sym2 patch_curvature_magnitude(float sin2, float phi) {
  return along_across(phi, std::abs(16.0 * sin2 - 4.0), 4.0);
}

Sym2 relative_curvature_bound(const HemisphereSamples& s) {
  const int M = s.layout.theta, N = s.layout.phi;
  // Each stratum's luminance once (it was taken five times a stratum, with a remainder each to
  // wrap phi); the neighbours' columns wrap by comparison.
  std::vector<double> y(s.radiance.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = double(luminance(s.radiance[i]));
  auto radiance = [&](int j, int k) {
    return y[size_t(j) * N + size_t(k < 0 ? k + N : k >= N ? k - N : k)];
  };
  Sym2 sum;
  double radiance_sum = 0;
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < N; ++k) {
      radiance_sum += radiance(j, k);
      const float d = s.distance[size_t(j) * N + k];
      if (!std::isfinite(d) || d <= 0) continue;  // a miss is infinitely far: no curvature
      double w = std::max({radiance(j, k), radiance(j, k - 1), radiance(j, k + 1)});
      if (j > 0) w = std::max(w, radiance(j - 1, k));
      if (j + 1 < M) w = std::max(w, radiance(j + 1, k));
      const Sym2 m = patch_curvature_magnitude(s.sin2[size_t(j) * N + k], s.phi[size_t(j) * N + k]);
      const double scale = w / (double(d) * double(d));
      sum.xx += m.xx * scale;
      sum.xy += m.xy * scale;
      sum.yy += m.yy * scale;
    }
  if (!(radiance_sum > 0)) return Sym2{};
  return Sym2{sum.xx / radiance_sum, sum.xy / radiance_sum, sum.yy / radiance_sum};
}

float hessian_radius(const HemisphereSamples& s, bool limit_dark) {
  const double lambda = relative_curvature_bound(s).largest_eigenvalue();
  if (lambda > 0) return float(std::sqrt(kSplitSphereCurvature / lambda));
  if (!limit_dark) return 1e30f;
  // No light came back from any stratum: the bound, relative to an irradiance of 0, says
  // nothing, yet light may lie just beyond the occluders (a point in a gap or a corner, whose
  // neighbours on the same plane are lit). The harmonic-mean distance bounds it as Ward's does.
  double inverse_distance_sum = 0;
  for (const float d : s.distance)
    if (std::isfinite(d) && d > 0) inverse_distance_sum += 1.0 / double(d);
  return inverse_distance_sum > 0 ? float(double(s.distance.size()) / inverse_distance_sum) : 1e30f;
}

}  // namespace icr
