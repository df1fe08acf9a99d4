/*
 * test_sampling.cpp: the sample warps of core/sampling.h and the local frame they are mapped
 * through (Frame, core/math.h), held to their densities:
 *  - cosine_hemisphere: unit directions with z >= 0, sin^2(theta) = u and phi = 2 pi v, and
 *    density cos(theta) / pi: mean cos(theta) is 2/3, mean x^2 = y^2 = 1/4, and a histogram
 *    over solid-angle cells matches the integral of cos / pi over each cell;
 *  - uniform_triangle: barycentrics inside the triangle, corners where documented, and a
 *    constant Jacobian (1/2), i.e. uniform density;
 *  - uniform_cone: unit directions inside the cone with cos(theta) uniform on [cos_max, 1]
 *    (uniform in solid angle);
 *  - stratum_2d: every stratum of the n x n grid exactly once, whatever the scramble.
 * Grid means use cell midpoints, whose quadrature error is bounded analytically (stated at each
 * tolerance); histograms use independent random samples and a chi-square bound.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "core/rng.h"
#include "core/sampling.h"

namespace icr {
namespace {

constexpr int kGrid = 512;  // 512 x 512 cell midpoints
constexpr float kLastUniform = 1.0f - 1.0f / 16777216.0f;  // the largest Rng::uniform()

float mid(int i, int n) { return (float(i) + 0.5f) / float(n); }

// Pearson's chi-square over bins with expected probabilities p (sum 1) from `samples` draws.
double chi_square(const std::vector<int>& counts, const std::vector<double>& p, int samples) {
  double chi = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    const double expected = p[i] * samples;
    chi += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  return chi;
}

// A chi-square with k degrees of freedom has mean k and standard deviation sqrt(2k): six of
// them above the mean is a false alarm about once in 10^6 runs (and the samples are fixed).
double chi_square_bound(int dof) { return dof + 6.0 * std::sqrt(2.0 * dof); }

TEST(CosineHemisphere, UnitDirectionsInTheUpperHemisphere) {
  std::vector<float> us = {0.0f, kLastUniform, 1.0f}, vs = {0.0f, 0.25f, kLastUniform};
  for (int i = 0; i < 64; ++i) {
    us.push_back(mid(i, 64));
    vs.push_back(mid(i, 64));
  }
  for (float u : us)
    for (float v : vs) {
      const Vec3 d = cosine_hemisphere(u, v);
      EXPECT_NEAR(length(d), 1.0f, 1e-6f) << u << ", " << v;
      EXPECT_GE(d.z, 0.0f) << u << ", " << v;
    }
  EXPECT_EQ(cosine_hemisphere(0, 0.3f).z, 1.0f);  // u = 0: the pole
  EXPECT_EQ(cosine_hemisphere(1, 0.3f).z, 0.0f);  // u = 1: the horizon
}

TEST(CosineHemisphere, MapsUToSinSquaredThetaAndVToPhi) {
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const float u = mid(i, 16), v = mid(j, 16);
      const Vec3 d = cosine_hemisphere(u, v);
      EXPECT_NEAR(d.x * d.x + d.y * d.y, u, 1e-6f);
      float phi = std::atan2(d.y, d.x);
      if (phi < 0) phi += 2 * kPi;
      EXPECT_NEAR(phi, 2 * kPi * v, 1e-5f);
    }
}

TEST(CosineHemisphere, MomentsOfTheCosineDensity) {
  // Under pdf cos/pi: E[cos] = (1/pi) int cos^2 dw = 2/3; E[cos^2] = 1/2; E[x^2] = E[y^2] = 1/4;
  // E[x] = E[y] = 0. The midpoint rule for int_0^1 sqrt(1 - u) du errs by less than h^1.5
  // (h = 1/512: 8.6e-5; the singular derivative at u = 1 dominates); the others are exact
  // on midpoints (polynomials of degree 1 in u, trigonometric sums over a full period).
  double cos_sum = 0, cos2 = 0, x = 0, y = 0, x2 = 0, y2 = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const Vec3 d = cosine_hemisphere(mid(i, kGrid), mid(j, kGrid));
      cos_sum += d.z;
      cos2 += double(d.z) * d.z;
      x += d.x;
      y += d.y;
      x2 += double(d.x) * d.x;
      y2 += double(d.y) * d.y;
    }
  const double n = double(kGrid) * kGrid;
  EXPECT_NEAR(cos_sum / n, 2.0 / 3.0, 1e-4);
  EXPECT_NEAR(cos2 / n, 0.5, 1e-5);
  EXPECT_NEAR(x / n, 0.0, 1e-5);
  EXPECT_NEAR(y / n, 0.0, 1e-5);
  EXPECT_NEAR(x2 / n, 0.25, 1e-5);
  EXPECT_NEAR(y2 / n, 0.25, 1e-5);
}

TEST(CosineHemisphere, HistogramMatchesCosineOverPi) {
  // Cells: 8 rings of equal theta width times 8 sectors of phi. The probability of a cell is
  // int cos/pi dw = (sin^2 theta1 - sin^2 theta0) / 2 * dphi / pi = (sin^2 theta1 - sin^2 theta0) / 8.
  constexpr int kRings = 8, kSectors = 8, kSamples = 200000;
  std::vector<int> counts(kRings * kSectors, 0);
  std::vector<double> p(kRings * kSectors);
  for (int r = 0; r < kRings; ++r) {
    const double t0 = (kPi / 2) * r / kRings, t1 = (kPi / 2) * (r + 1) / kRings;
    for (int s = 0; s < kSectors; ++s)
      p[r * kSectors + s] = (std::sin(t1) * std::sin(t1) - std::sin(t0) * std::sin(t0)) / 2 * (2 * kPi / kSectors) / kPi;
  }
  Rng rng(12345, 6789);
  for (int i = 0; i < kSamples; ++i) {
    const float u = rng.uniform(), v = rng.uniform();
    const Vec3 d = cosine_hemisphere(u, v);
    const double theta = std::acos(std::clamp(double(d.z), -1.0, 1.0));
    double phi = std::atan2(d.y, d.x);
    if (phi < 0) phi += 2 * kPi;
    const int r = std::min(kRings - 1, int(theta / (kPi / 2) * kRings));
    const int s = std::min(kSectors - 1, int(phi / (2 * kPi) * kSectors));
    ++counts[r * kSectors + s];
  }
  EXPECT_LT(chi_square(counts, p, kSamples), chi_square_bound(kRings * kSectors - 1));
}

TEST(Frame, IsRightHandedAndOrthonormal) {
  std::vector<Vec3> normals = {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0, -1, 0),
                               normalize(Vec3(1e-4f, 0, -1)), normalize(Vec3(0, 1e-4f, 1))};
  Rng rng(99);
  for (int i = 0; i < 200; ++i) {
    const float z = 2 * rng.uniform() - 1, phi = 2 * kPi * rng.uniform(), r = std::sqrt(std::max(0.0f, 1 - z * z));
    normals.push_back(normalize(Vec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  for (Vec3 n : normals) {
    const Frame f(n);
    EXPECT_NEAR(length(f.t), 1.0f, 1e-5f);
    EXPECT_NEAR(length(f.b), 1.0f, 1e-5f);
    EXPECT_NEAR(dot(f.t, f.b), 0.0f, 1e-5f);
    EXPECT_NEAR(dot(f.t, n), 0.0f, 1e-5f);
    EXPECT_NEAR(dot(f.b, n), 0.0f, 1e-5f);
    const Vec3 c = cross(f.t, f.b);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], n[k], 1e-5f) << "normal (" << n.x << ", " << n.y << ", " << n.z << ")";
    // A local direction keeps its cosine with the normal.
    const Vec3 local = cosine_hemisphere(0.3f, 0.7f);
    EXPECT_NEAR(dot(f.to_world(local), n), local.z, 1e-5f);
    EXPECT_NEAR(length(f.to_world(local)), 1.0f, 1e-5f);
  }
}

TEST(UniformTriangle, BarycentricsStayInsideTheTriangle) {
  for (int i = 0; i <= 64; ++i)
    for (int j = 0; j <= 64; ++j) {
      float b0, b1;
      uniform_triangle(float(i) / 64, float(j) / 64, b0, b1);
      EXPECT_GE(b0, 0.0f);
      EXPECT_GE(b1, 0.0f);
      EXPECT_LE(b0 + b1, 1.0f);
    }
}

TEST(UniformTriangle, CornersOfTheSquare) {
  // Heitz's map: (0,0) -> vertex 2 (b0 = b1 = 0), (1,0) -> vertex 0, (0,1) -> vertex 1,
  // (1,1) -> the midpoint of the edge between vertices 0 and 1; the diagonal u = v -> the median.
  float b0, b1;
  uniform_triangle(0, 0, b0, b1);
  EXPECT_EQ(b0, 0.0f);
  EXPECT_EQ(b1, 0.0f);
  uniform_triangle(1, 0, b0, b1);
  EXPECT_EQ(b0, 1.0f);
  EXPECT_EQ(b1, 0.0f);
  uniform_triangle(0, 1, b0, b1);
  EXPECT_EQ(b0, 0.0f);
  EXPECT_EQ(b1, 1.0f);
  uniform_triangle(1, 1, b0, b1);
  EXPECT_EQ(b0, 0.5f);
  EXPECT_EQ(b1, 0.5f);
  uniform_triangle(0.5f, 0.5f, b0, b1);
  EXPECT_EQ(b0, 0.25f);
  EXPECT_EQ(b1, 0.25f);
}

TEST(UniformTriangle, HasAConstantJacobianSoTheDensityIsUniform) {
  // The map is linear on each half of the square (v > u, v <= u); a uniform density stays
  // uniform exactly when |det J| is the same everywhere: the triangle's area 1/2.
  Rng rng(4242);
  const float h = 1.0f / 1024;
  int tested = 0;
  for (int i = 0; i < 2000; ++i) {
    const float u = rng.uniform() * (1 - 2 * h), v = rng.uniform() * (1 - 2 * h);
    if (std::fabs(u - v) < 4 * h) continue;  // a difference step would cross the fold
    float b0, b1, b0u, b1u, b0v, b1v;
    uniform_triangle(u, v, b0, b1);
    uniform_triangle(u + h, v, b0u, b1u);
    uniform_triangle(u, v + h, b0v, b1v);
    const float det = ((b0u - b0) * (b1v - b1) - (b1u - b1) * (b0v - b0)) / (h * h);
    EXPECT_NEAR(std::fabs(det), 0.5f, 2e-3f) << u << ", " << v;
    // The halves map to disjoint halves of the triangle: b1 > b0 exactly when v > u.
    EXPECT_EQ(v > u, b1 > b0) << u << ", " << v;
    ++tested;
  }
  EXPECT_GT(tested, 1900);
}

TEST(UniformTriangle, MeanIsTheCentroid) {
  // E[b0] = E[b1] = 1/3 and E[b0^2] = int_0^1 b^2 2(1 - b) db = 1/6 for a uniform point.
  // Midpoints of a 512 x 512 grid: exact on cells off the diagonal, O(h) on the 512 cells it
  // crosses (area 512 h^2), so the error is O(h^2) = 4e-6.
  double s0 = 0, s1 = 0, s00 = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      float b0, b1;
      uniform_triangle(mid(i, kGrid), mid(j, kGrid), b0, b1);
      s0 += b0;
      s1 += b1;
      s00 += double(b0) * b0;
    }
  const double n = double(kGrid) * kGrid;
  EXPECT_NEAR(s0 / n, 1.0 / 3.0, 2e-5);
  EXPECT_NEAR(s1 / n, 1.0 / 3.0, 2e-5);
  EXPECT_NEAR(s00 / n, 1.0 / 6.0, 2e-5);
}

TEST(UniformCone, DirectionsInsideTheConeWithUniformCosine) {
  for (float cos_max : {0.9f, 0.5f, 0.0f, -0.5f}) {
    for (float u : {0.0f, 0.25f, 0.5f, kLastUniform, 1.0f})
      for (float v : {0.0f, 0.3f, kLastUniform}) {
        const Vec3 d = uniform_cone(u, v, cos_max);
        EXPECT_NEAR(length(d), 1.0f, 1e-6f);
        EXPECT_GE(d.z, cos_max - 1e-6f);
        EXPECT_LE(d.z, 1.0f);
        // cos(theta) is linear in u: uniform on [cos_max, 1], i.e. uniform in solid angle
        // (the area of a spherical zone is proportional to its height).
        EXPECT_NEAR(d.z, 1 - u * (1 - cos_max), 1e-6f);
      }
    EXPECT_EQ(uniform_cone(0, 0.4f, cos_max).z, 1.0f);                 // u = 0: the axis
    EXPECT_NEAR(uniform_cone(1, 0.4f, cos_max).z, cos_max, 1e-7f);     // u = 1: the rim
  }
  const Vec3 degenerate = uniform_cone(0.7f, 0.2f, 1.0f);  // a cone of angle 0 is the axis
  EXPECT_EQ(degenerate.x, 0.0f);
  EXPECT_EQ(degenerate.y, 0.0f);
  EXPECT_EQ(degenerate.z, 1.0f);
}

TEST(UniformCone, MomentsOfAUniformCap) {
  // z uniform on [c, 1]: E[z] = (1 + c)/2, E[z^2] = (1 + c + c^2)/3; x and y average 0.
  // Midpoints: E[u] exact, E[u^2] low by 1/(12 N^2) (N = 512: 3e-7).
  for (float c : {0.95f, 0.5f, -1.0f}) {
    double z = 0, z2 = 0, x = 0, y = 0;
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < 64; ++j) {
        const Vec3 d = uniform_cone(mid(i, kGrid), mid(j, 64), c);
        z += d.z;
        z2 += double(d.z) * d.z;
        x += d.x;
        y += d.y;
      }
    const double n = double(kGrid) * 64;
    EXPECT_NEAR(z / n, (1 + c) / 2.0, 1e-5) << c;
    EXPECT_NEAR(z2 / n, (1 + c + double(c) * c) / 3.0, 1e-5) << c;
    EXPECT_NEAR(x / n, 0.0, 1e-5) << c;
    EXPECT_NEAR(y / n, 0.0, 1e-5) << c;
  }
}

TEST(Stratum2d, CoversEveryStratumExactlyOnce) {
  for (int n : {1, 2, 3, 4, 5, 7, 8, 16}) {
    for (uint32_t scramble : {0u, 1u, 2u, 12345u, 0xffffffffu, 0x9e3779b9u}) {
      std::vector<int> hits(size_t(n) * size_t(n), 0);
      for (int i = 0; i < n * n; ++i) {
        int sx = -1, sy = -1;
        stratum_2d(i, n, scramble, sx, sy);
        ASSERT_GE(sx, 0);
        ASSERT_LT(sx, n);
        ASSERT_GE(sy, 0);
        ASSERT_LT(sy, n);
        ++hits[size_t(sy) * size_t(n) + size_t(sx)];
      }
      for (int s = 0; s < n * n; ++s) EXPECT_EQ(hits[size_t(s)], 1) << "n " << n << " scramble " << scramble << " stratum " << s;
    }
  }
}

TEST(Stratum2d, ScrambleVariesTheOrder) {
  // Neighbouring pixels must not share the stratum order: over pixel keys 0..255, every one of
  // the 16 strata of a 4 x 4 grid comes first for some pixel, and adjacent keys mostly differ.
  std::set<int> first;
  int same_as_neighbour = 0;
  int previous = -1;
  for (uint32_t key = 0; key < 256; ++key) {
    int sx, sy;
    stratum_2d(0, 4, key, sx, sy);
    const int s = sy * 4 + sx;
    first.insert(s);
    if (s == previous) ++same_as_neighbour;
    previous = s;
  }
  EXPECT_EQ(first.size(), 16u);
  EXPECT_LT(same_as_neighbour, 48);  // 1 in 16 expected (16 of 255) for independent orders
}

TEST(Stratified1d, NConsecutiveSamplesTakeEveryStratumOnce) {
  for (uint32_t scramble : {0u, 99u, 31337u})
    for (int n : {1, 2, 6, 9, 36}) {
      std::vector<int> strata(size_t(n), 0);
      for (int i = 0; i < n; ++i) {
        const float x = stratified_1d(i, n, scramble, 0.5f);
        ASSERT_GE(x, 0.0f);
        ASSERT_LT(x, 1.0f);
        ++strata[size_t(x * float(n))];
      }
      for (int count : strata) EXPECT_EQ(count, 1) << "scramble " << scramble << ", n " << n;
    }
  EXPECT_LT(stratified_1d(0, 4, 5u, 0.9999999f), 1.0f);  // a jitter just under 1 stays in [0, 1)
}

}  // namespace
}  // namespace icr
