/*
 * test_transform.cpp: a mesh's Transform (scene/scene_desc.h; scenes/README.md): scale, then
 * rotation about x, then y, then z (degrees, right-handed: +90 about x takes +y to +z), then
 * translation.
 *  - Quarter turns and translations show each step and their order (a different order moves
 *    the test points elsewhere); arbitrary angles agree with rotations built independently
 *    (Rodrigues' formula about each axis in turn).
 *  - apply_normal is the inverse transpose of the linear part: under non-uniform scale the
 *    transformed normal stays perpendicular to the transformed tangents, has unit length and
 *    (for positive scales) points the way cross(T1, T2) does.
 */
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "scene/scene_desc.h"

namespace icr {
namespace {

void expect_vec_near(Vec3 got, Vec3 want, float tol, const char* what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

Transform make(Vec3 scale, Vec3 rotate_deg, Vec3 translate) {
  Transform t;
  t.scale = scale;
  t.rotate_deg = rotate_deg;
  t.translate = translate;
  return t;
}

// Right-handed rotation of v about a unit axis (Rodrigues), in double precision.
Vec3 rodrigues(Vec3 v, Vec3 axis, double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180, c = std::cos(a), s = std::sin(a);
  const Vec3 k = cross(axis, v);
  const double d = dot(axis, v) * (1 - c);
  return {float(v.x * c + k.x * s + axis.x * d), float(v.y * c + k.y * s + axis.y * d),
          float(v.z * c + k.z * s + axis.z * d)};
}

// The linear part: where the transform takes a direction (the translation dropped first, so
// that no rounding of a large offset enters).
Vec3 linear(Transform t, Vec3 d) {
  t.translate = Vec3(0);
  return t.apply_point(d);
}

TEST(Transform, IdentityByDefault) {
  const Transform t;
  for (Vec3 p : {Vec3(0), Vec3(1, -2, 3), Vec3(1e4f, 5e-3f, -7)}) {
    const Vec3 q = t.apply_point(p);
    EXPECT_EQ(q.x, p.x);
    EXPECT_EQ(q.y, p.y);
    EXPECT_EQ(q.z, p.z);
  }
  const Vec3 n = normalize(Vec3(1, 2, 3));
  expect_vec_near(t.apply_normal(n), n, 1e-6f, "normal");  // renormalized: to rounding
}

TEST(Transform, EachStepAlone) {
  expect_vec_near(make({2, 3, 4}, {0, 0, 0}, {0, 0, 0}).apply_point({1, 1, -1}), {2, 3, -4}, 0, "scale");
  expect_vec_near(make({1, 1, 1}, {0, 0, 0}, {5, -6, 7}).apply_point({1, 2, 3}), {6, -4, 10}, 0, "translate");
  // Right-handed quarter turns: x: y -> z, z -> -y; y: z -> x, x -> -z; z: x -> y, y -> -x.
  const float eps = 1e-6f;
  expect_vec_near(make({1, 1, 1}, {90, 0, 0}, {0, 0, 0}).apply_point({0, 1, 0}), {0, 0, 1}, eps, "x: y -> z");
  expect_vec_near(make({1, 1, 1}, {90, 0, 0}, {0, 0, 0}).apply_point({0, 0, 1}), {0, -1, 0}, eps, "x: z -> -y");
  expect_vec_near(make({1, 1, 1}, {0, 90, 0}, {0, 0, 0}).apply_point({0, 0, 1}), {1, 0, 0}, eps, "y: z -> x");
  expect_vec_near(make({1, 1, 1}, {0, 90, 0}, {0, 0, 0}).apply_point({1, 0, 0}), {0, 0, -1}, eps, "y: x -> -z");
  expect_vec_near(make({1, 1, 1}, {0, 0, 90}, {0, 0, 0}).apply_point({1, 0, 0}), {0, 1, 0}, eps, "z: x -> y");
  expect_vec_near(make({1, 1, 1}, {0, 0, 90}, {0, 0, 0}).apply_point({0, 1, 0}), {-1, 0, 0}, eps, "z: y -> -x");
  // An axis is fixed by its own rotation.
  expect_vec_near(make({1, 1, 1}, {37, 0, 0}, {0, 0, 0}).apply_point({2, 0, 0}), {2, 0, 0}, eps, "x fixed");
}

TEST(Transform, ScaleBeforeRotation) {
  // Scale x by 2, then turn 90 about z: (1,0,0) -> (2,0,0) -> (0,2,0). Rotating first would
  // give (0,1,0) scaled to (0,1,0).
  expect_vec_near(make({2, 1, 1}, {0, 0, 90}, {0, 0, 0}).apply_point({1, 0, 0}), {0, 2, 0}, 1e-6f, "scale, rotate");
}

TEST(Transform, RotationsInTheOrderXYZ) {
  const float eps = 1e-6f;
  // x then y: (0,1,0) -x-> (0,0,1) -y-> (1,0,0). (y first: (0,1,0) -y-> (0,1,0) -x-> (0,0,1).)
  expect_vec_near(make({1, 1, 1}, {90, 90, 0}, {0, 0, 0}).apply_point({0, 1, 0}), {1, 0, 0}, eps, "x, y");
  // y then z: (0,0,1) -y-> (1,0,0) -z-> (0,1,0). (z first: (0,0,1) -z-> (0,0,1) -y-> (1,0,0).)
  expect_vec_near(make({1, 1, 1}, {0, 90, 90}, {0, 0, 0}).apply_point({0, 0, 1}), {0, 1, 0}, eps, "y, z");
  // x then z: (0,1,0) -x-> (0,0,1) -z-> (0,0,1). (z first: (0,1,0) -z-> (-1,0,0) -x-> (-1,0,0).)
  expect_vec_near(make({1, 1, 1}, {90, 0, 90}, {0, 0, 0}).apply_point({0, 1, 0}), {0, 0, 1}, eps, "x, z");
}

TEST(Transform, TranslationLast) {
  // Scale 2 then translate (1,0,0): (1,0,0) -> (3,0,0); translating first would give (4,0,0).
  expect_vec_near(make({2, 2, 2}, {0, 0, 0}, {1, 0, 0}).apply_point({1, 0, 0}), {3, 0, 0}, 0, "scale, translate");
  // Rotate then translate: (1,0,0) -z90-> (0,1,0) -> (0,1,5).
  expect_vec_near(make({1, 1, 1}, {0, 0, 90}, {0, 0, 5}).apply_point({1, 0, 0}), {0, 1, 5}, 1e-6f, "rotate, translate");
}

TEST(Transform, ArbitraryAnglesMatchIndependentRotations) {
  Rng rng(2718);
  for (int i = 0; i < 100; ++i) {
    const Vec3 s(0.2f + 3 * rng.uniform(), 0.2f + 3 * rng.uniform(), 0.2f + 3 * rng.uniform());
    const Vec3 r(360 * rng.uniform() - 180, 360 * rng.uniform() - 180, 360 * rng.uniform() - 180);
    const Vec3 t(10 * rng.uniform() - 5, 10 * rng.uniform() - 5, 10 * rng.uniform() - 5);
    const Vec3 p(4 * rng.uniform() - 2, 4 * rng.uniform() - 2, 4 * rng.uniform() - 2);
    Vec3 want = p * s;
    want = rodrigues(want, {1, 0, 0}, r.x);
    want = rodrigues(want, {0, 1, 0}, r.y);
    want = rodrigues(want, {0, 0, 1}, r.z);
    want += t;
    expect_vec_near(make(s, r, t).apply_point(p), want, 1e-5f * (1 + length(want)), "random transform");
  }
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
  Rng rng(1618);
  for (int i = 0; i < 200; ++i) {
    // Scales up to 20:1 between axes, negative (mirroring) ones among them.
    Vec3 s(0.25f + 4.75f * rng.uniform(), 0.25f + 4.75f * rng.uniform(), 0.25f + 4.75f * rng.uniform());
    const bool mirrored = i % 4 == 3;
    if (mirrored) s.y = -s.y;
    const Transform tf = make(s, {360 * rng.uniform(), 360 * rng.uniform(), 360 * rng.uniform()},
                              {100 * rng.uniform(), -50, 3});
    // A surface's tangents and its normal.
    const Vec3 t1 = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    Vec3 t2 = cross(t1, normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() + 0.1f)));
    if (length(t2) < 0.1f) continue;  // nearly parallel picks: no well-defined second tangent
    t2 = normalize(t2);
    const Vec3 n = normalize(cross(t1, t2));
    const Vec3 T1 = linear(tf, t1), T2 = linear(tf, t2);
    const Vec3 N = tf.apply_normal(n);
    EXPECT_NEAR(length(N), 1.0f, 1e-6f);
    EXPECT_NEAR(dot(N, T1) / length(T1), 0.0f, 2e-5f) << "sample " << i;
    EXPECT_NEAR(dot(N, T2) / length(T2), 0.0f, 2e-5f) << "sample " << i;
    // Orientation: cross(M t1, M t2) = det(M) M^-T cross(t1, t2), so the transformed normal agrees
    // with the transformed surface's cross product unless the transform mirrors.
    const float side = dot(N, normalize(cross(T1, T2)));
    EXPECT_NEAR(std::fabs(side), 1.0f, 1e-4f);
    EXPECT_EQ(side > 0, !mirrored) << "sample " << i;
  }
}

TEST(Transform, NormalOfAScaledPlane) {
  // The plane x + y = 0 (normal (1,1,0)/sqrt 2) squashed by 1/2 along x: its point (1,-1,0)
  // goes to (0.5,-1,0), so the new plane is 2x + y = 0, with normal (2,1,0)/sqrt 5.
  const Transform squash = make({0.5f, 1, 1}, {0, 0, 0}, {0, 0, 0});
  expect_vec_near(squash.apply_normal(normalize(Vec3(1, 1, 0))), normalize(Vec3(2, 1, 0)), 1e-6f, "squashed plane");
  // A uniform scale leaves normals alone; translation never touches them.
  const Vec3 n = normalize(Vec3(-1, 4, 2));
  expect_vec_near(make({3, 3, 3}, {0, 0, 0}, {9, 9, 9}).apply_normal(n), n, 1e-6f, "uniform scale");
  // Rotation turns normals as it turns points.
  expect_vec_near(make({1, 1, 1}, {0, 0, 90}, {1, 2, 3}).apply_normal({1, 0, 0}), {0, 1, 0}, 1e-6f, "rotated normal");
}

}  // namespace
}  // namespace icr
