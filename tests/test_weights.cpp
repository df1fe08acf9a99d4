/*
 * test_weights.cpp: Ward's record error, weight and validity and the gradient-corrected
 * estimate (cache/weights.h), at configurations whose values follow from the formulas:
 *   e = |x - x_i| / R_i + sqrt(1 - n . n_i),  w = 1/e - 1/a for e < a, else 0,
 *   E(x, n) = E_i + (n_i x n) . grad_r + (x - x_i) . grad_t.
 * A record has error 0 at its own position, reaches the threshold a exactly at distance a R_i,
 * and the normal term is sqrt(1 - cos) of the angle between the normals. The translational
 * term reproduces a linear field exactly; with no rotation the rotational term vanishes.
 * RecordGeometry's four-at-a-time weights (record_weights.h) equal the scalar ones bit for bit.
 */
#include <gtest/gtest.h>

#include <cmath>

#include <cstring>
#include <vector>

#include "cache/record_weights.h"
#include "cache/weights.h"
#include "core/rng.h"

namespace icr {
namespace {

const Vec3 kUp(0, 0, 1);

Vec3 tilted_from_up(float degrees) {  // the unit vector at `degrees` from +z, in the x-z plane
  const float t = degrees * kPi / 180.0f;
  return {std::sin(t), 0, std::cos(t)};
}

TEST(WardError, IsZeroAtTheRecordItself) {
  // An oblique unit normal: dot(n, n) rounds below 1, which must not count as a deviation.
  const Vec3 n = normalize(Vec3(1, 2, 3));
  const Vec3 xi(4, -5, 6);
  EXPECT_EQ(ward_error(xi, n, xi, n, 2.0f), 0.0f);
  EXPECT_EQ(ward_error(xi, kUp, xi, kUp, 0.5f), 0.0f);
}

TEST(WardError, DistanceTermIsDistanceOverRadius) {
  const Vec3 xi(1, 2, 3);
  const float radius = 4.0f;
  // Any direction: the distance term does not care whether x lies in the tangent plane.
  for (Vec3 d : {Vec3(1, 0, 0), Vec3(0, -3, 0), Vec3(0, 0, 2), Vec3(1, 2, 2)})
    EXPECT_NEAR(ward_error(xi + d, kUp, xi, kUp, radius), length(d) / radius, 1e-6f);
}

TEST(WardError, ReachesTheAccuracyAtDistanceATimesR) {
  const float a = 0.25f, radius = 2.0f;
  const Vec3 xi(0, 0, 0);
  const Vec3 at_boundary = xi + Vec3(a * radius, 0, 0);  // 0.5: exact in binary
  EXPECT_EQ(ward_error(at_boundary, kUp, xi, kUp, radius), a);
  EXPECT_EQ(record_weight(ward_error(at_boundary, kUp, xi, kUp, radius), a), 0.0f);  // invalid at e = a
  const Vec3 just_inside = xi + Vec3(0.999f * a * radius, 0, 0);
  const float e = ward_error(just_inside, kUp, xi, kUp, radius);
  EXPECT_LT(e, a);
  EXPECT_GT(record_weight(e, a), 0.0f);
  EXPECT_LT(record_weight(e, a), 0.01f);  // 1/e - 1/a = 0.004 at e = 0.999 a: continuous at the boundary
}

TEST(WardError, NormalTermIsSqrtOfOneMinusCosine) {
  const Vec3 xi(3, 3, 3);
  for (float degrees : {1.0f, 10.0f, 45.0f, 60.0f, 90.0f}) {
    const Vec3 n = tilted_from_up(degrees);
    const float expected = std::sqrt(1.0f - std::cos(degrees * kPi / 180.0f));
    EXPECT_NEAR(ward_error(xi, n, xi, kUp, 1.0f), expected, 2e-6f) << degrees << " degrees";
  }
  EXPECT_NEAR(ward_error(xi, tilted_from_up(60), xi, kUp, 1.0f), std::sqrt(0.5f), 1e-6f);  // cos 60 = 1/2
  // Below 0.1 degrees the deviation counts as none (rounding of dot products would otherwise
  // cap a record's weight at its own position).
  EXPECT_EQ(ward_error(xi, tilted_from_up(0.05f), xi, kUp, 1.0f), 0.0f);
  // Opposite normals: 1 - cos = 2.
  EXPECT_NEAR(ward_error(xi, -kUp, xi, kUp, 1.0f), std::sqrt(2.0f), 1e-6f);
}

TEST(WardError, TermsAdd) {
  const Vec3 xi(0, 0, 0), n = tilted_from_up(60);
  EXPECT_NEAR(ward_error(Vec3(0.75f, 0, 0), n, xi, kUp, 3.0f), 0.25f + std::sqrt(0.5f), 1e-6f);
}

TEST(RecordWeight, IsOneOverErrorMinusOneOverAccuracy) {
  const float a = 0.25f;
  EXPECT_EQ(record_weight(0.125f, a), 4.0f);   // 8 - 4
  EXPECT_EQ(record_weight(0.0625f, a), 12.0f); // 16 - 4
  EXPECT_EQ(record_weight(a, a), 0.0f);
  EXPECT_EQ(record_weight(1.0f, a), 0.0f);
  // At e = 0 the weight is capped (1 / 1e-6), not infinite.
  EXPECT_FLOAT_EQ(record_weight(0.0f, a), 1e6f - 4.0f);
  EXPECT_TRUE(std::isfinite(record_weight(0.0f, a)));
  // Falls monotonically with the error, to 0 at the threshold.
  float previous = record_weight(0.0f, a);
  for (int i = 1; i <= 100; ++i) {
    const float w = record_weight(a * float(i) / 100.0f, a);
    EXPECT_LT(w, previous) << i;
    previous = w;
  }
  EXPECT_EQ(previous, 0.0f);
}

TEST(RecordWeight, ApproachesZeroContinuouslyAtTheThreshold) {
  const float a = 0.5f;
  for (float delta : {1e-2f, 1e-3f, 1e-4f}) {
    // 1/(a - delta) - 1/a = delta / (a (a - delta)) ~ delta / a^2
    const float expected = delta / (a * (a - delta));
    EXPECT_NEAR(record_weight(a - delta, a), expected, 1e-6f + 1e-3f * expected) << delta;
  }
}

TEST(RecordInFront, PointBehindTheRecordsTangentPlane) {
  // Record at the origin on the plane z = 0, facing +z, R = 1: the tolerance is 0.05 R.
  const Vec3 xi(0, 0, 0);
  EXPECT_FALSE(record_in_front(Vec3(0.5f, 0.3f, 0), kUp, xi, kUp, 1.0f));   // on the plane
  EXPECT_FALSE(record_in_front(Vec3(0.5f, 0, 0.2f), kUp, xi, kUp, 1.0f));   // above it
  EXPECT_FALSE(record_in_front(Vec3(0.5f, 0, -0.04f), kUp, xi, kUp, 1.0f)); // within the tolerance
  EXPECT_TRUE(record_in_front(Vec3(0.5f, 0, -0.06f), kUp, xi, kUp, 1.0f));  // below it: the record is in front
  EXPECT_TRUE(record_in_front(Vec3(0, 0, -0.5f), kUp, xi, kUp, 1.0f));
  // The tolerance scales with the radius.
  EXPECT_FALSE(record_in_front(Vec3(0, 0, -0.1f), kUp, xi, kUp, 4.0f));
  EXPECT_TRUE(record_in_front(Vec3(0, 0, -0.3f), kUp, xi, kUp, 4.0f));
}

TEST(RecordInFront, UsesTheMeanOfBothNormals) {
  // Concave corner: record on the floor (normal +z) at the origin, point on a wall x = -1 with
  // normal +x, 0.5 above the floor. d = (x - x_i) . (n + n_i)/2 = ((-1)(1) + (0.5)(1)) / 2 = -0.25.
  const Vec3 xi(0, 0, 0), x(-1, 0, 0.5f), n(1, 0, 0);
  EXPECT_TRUE(record_in_front(x, n, xi, kUp, 1.0f));   // -0.25 < -0.05
  EXPECT_FALSE(record_in_front(x, n, xi, kUp, 10.0f)); // -0.25 > -0.5
  // Convex corner (point on the wall's outside, normal -x): d = (1 + 0.5)/2 > 0.
  EXPECT_FALSE(record_in_front(x, -n, xi, kUp, 1.0f));
}

TEST(Extrapolate, ReproducesALinearFieldExactly) {
  // E(x) = E0 + G . (x - x0) per channel; a record at x_i holding E(x_i) and grad_t = G, with
  // the same normal everywhere, must predict E(x) at any x.
  const Vec3 x0(1, 2, 3), e0(0.5f, 1.0f, 2.0f);
  const Vec3 grad[3] = {Vec3(0.01f, -0.02f, 0.005f), Vec3(-0.03f, 0.0f, 0.04f), Vec3(0.0f, 0.002f, -0.001f)};
  const Vec3 rot[3] = {Vec3(5, 6, 7), Vec3(-1, 2, -3), Vec3(9, 8, 7)};  // irrelevant: no rotation
  auto field = [&](Vec3 x) {
    return Vec3(e0.x + dot(grad[0], x - x0), e0.y + dot(grad[1], x - x0), e0.z + dot(grad[2], x - x0));
  };
  const Vec3 n = normalize(Vec3(0.3f, -0.4f, 0.866f));
  Rng rng(7);
  for (int i = 0; i < 100; ++i) {
    const Vec3 xi(rng.uniform() * 20 - 10, rng.uniform() * 20 - 10, rng.uniform() * 20 - 10);
    const Vec3 x = xi + Vec3(rng.uniform() * 4 - 2, rng.uniform() * 4 - 2, rng.uniform() * 4 - 2);
    const Vec3 predicted = extrapolate(x, n, xi, n, field(xi), rot, grad);
    const Vec3 expected = field(x);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(predicted[c], expected[c], 2e-6f) << "sample " << i << " channel " << c;
  }
  // Dyadic values: exact.
  const Vec3 g2[3] = {Vec3(0.5f, -0.25f, 0.125f), Vec3(0), Vec3(1, 1, 1)};
  const Vec3 e = extrapolate(Vec3(2, 4, -8), kUp, Vec3(0), kUp, Vec3(3, 3, 3), rot, g2);
  EXPECT_EQ(e.x, 3.0f + 1.0f - 1.0f - 1.0f);
  EXPECT_EQ(e.y, 3.0f);
  EXPECT_EQ(e.z, 3.0f + 2.0f + 4.0f - 8.0f);
}

TEST(Extrapolate, IsTheIdentityAtTheRecordWithNoRotation) {
  const Vec3 rot[3] = {Vec3(5, 6, 7), Vec3(-1, 2, -3), Vec3(9, 8, 7)};
  const Vec3 trans[3] = {Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 9)};
  const Vec3 xi(1, -2, 3), e(0.25f, 0.5f, 0.75f);
  for (Vec3 n : {kUp, normalize(Vec3(1, 2, 3)), normalize(Vec3(-0.2f, 0.9f, -0.1f))}) {
    const Vec3 out = extrapolate(xi, n, xi, n, e, rot, trans);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(out[c], e[c]);
  }
}

TEST(Extrapolate, RotationalTermIsCrossOfNormalsDotGradient) {
  // n_i = +z, n tilted by t towards +x: n_i x n = (0, sin t, 0), the rotation vector (axis +y)
  // scaled by sin t; only grad_r's y component contributes.
  const Vec3 rot[3] = {Vec3(100, 2, -100), Vec3(100, -4, 100), Vec3(-100, 0.5f, 100)};
  const Vec3 trans[3] = {Vec3(0), Vec3(0), Vec3(0)};
  const Vec3 xi(0), e(1, 1, 1);
  for (float degrees : {1.0f, 5.0f, 30.0f}) {
    const float s = std::sin(degrees * kPi / 180);
    const Vec3 out = extrapolate(xi, tilted_from_up(degrees), xi, kUp, e, rot, trans);
    EXPECT_NEAR(out.x, 1 + 2 * s, 1e-5f) << degrees;
    EXPECT_NEAR(out.y, 1 - 4 * s, 1e-5f) << degrees;
    EXPECT_NEAR(out.z, 1 + 0.5f * s, 1e-5f) << degrees;
  }
  // Both terms together add.
  const Vec3 trans2[3] = {Vec3(0.5f, 0, 0), Vec3(0), Vec3(0)};
  const float s = std::sin(10 * kPi / 180);
  EXPECT_NEAR(extrapolate(Vec3(2, 0, 0), tilted_from_up(10), xi, kUp, e, rot, trans2).x, 1 + 2 * s + 1, 1e-5f);
}

// The SIMD weights are the scalar test's bits, at points spread around lists of records near
// every boundary of validity: the reach a R, the normal threshold, the in-front plane, the
// record's own position (error 0) and normals within 1e-6 of the record's.
TEST(RecordGeometry, WeightsEqualTheScalarTestBitForBit) {
  Rng rng(41, 7);
  const float accuracy = 0.35f;
  const auto unit = [&] {
    const Vec3 v(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
    return length(v) > 1e-3f ? normalize(v) : kUp;
  };
  int valid = 0, invalid = 0, compared = 0;
  for (int list = 0; list < 2000; ++list) {
    RecordGeometry geometry;
    geometry.reset(accuracy);
    std::vector<Vec3> positions, normals;
    std::vector<float> radii;
    const int count = 1 + list % 11;  // partial steps of four too
    for (int i = 0; i < count; ++i) {
      positions.push_back(Vec3(rng.uniform(), rng.uniform(), rng.uniform()));
      normals.push_back(list % 3 == 0 ? kUp : unit());
      radii.push_back(0.05f + rng.uniform() * 0.5f);
      geometry.add(positions.back(), normals.back(), radii.back());
    }
    ASSERT_EQ(geometry.size(), size_t(count));
    ASSERT_EQ(geometry.padded_size() % RecordGeometry::kLanes, 0u);
    std::vector<float> simd(geometry.padded_size()), scalar(geometry.padded_size());
    for (int q = 0; q < 20; ++q) {
      const size_t k = size_t(rng.uniform() * float(count)) % size_t(count);
      // Near record k: at it, on its reach, or anywhere out to twice its reach.
      const float scale = q % 5 == 0 ? 0.0f : (q % 5 == 1 ? 1.0f : 2.0f * rng.uniform());
      const Vec3 x = positions[k] + unit() * (accuracy * radii[k] * scale);
      const Vec3 n = q % 4 == 0 ? normals[k] : (q % 4 == 1 ? normalize(normals[k] + unit() * 1e-3f) : unit());
      geometry.weights(x, n, simd.data());
      geometry.weights_scalar(x, n, scalar.data());
      ASSERT_EQ(std::memcmp(simd.data(), scalar.data(), simd.size() * sizeof(float)), 0) << "list " << list << " query " << q;
      for (int i = 0; i < count; ++i) {
        const Vec3 d = x - positions[size_t(i)];
        const bool beyond = dot(d, d) >= accuracy * accuracy * radii[size_t(i)] * radii[size_t(i)];
        const float expected =
            beyond ? 0.0f : valid_weight(x, n, positions[size_t(i)], normals[size_t(i)], radii[size_t(i)], accuracy);
        ASSERT_EQ(simd[size_t(i)], expected) << "list " << list << " query " << q << " record " << i;
        (expected > 0 ? valid : invalid)++;
        ++compared;
      }
      for (size_t i = size_t(count); i < simd.size(); ++i) ASSERT_EQ(simd[i], 0.0f) << "padding lane " << i;
    }
  }
  EXPECT_GT(valid, 5000) << "the test must see valid records";
  EXPECT_GT(invalid, 20000) << "and invalid ones";
  EXPECT_GT(compared, 200000);
}

}  // namespace
}  // namespace icr
