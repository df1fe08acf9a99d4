/*
 * test_hessian.cpp: the Hessian record radius (gi/hessian.h).
 *  - A patch's curvature formula against finite differences of its projected solid angle.
 *  - Closed-form cases: a uniform hemisphere's signed curvature is 0; the split sphere's radius
 *    is its distance; the radius scales with distance and not with radiance; a black occluder
 *    counts at its edges; a near dark surface counts less than a near bright one.
 *  - On the Cornell floor, the bound is at least the curvature of the irradiance measured by
 *    finite differences (records of many rays with the same random streams).
 * That its records fall as accuracy grows is in test_irradiance_cache, beside Ward's.
 */
#include <gtest/gtest.h>

#include <cmath>

#include "gi/hessian.h"
#include "scene/scene.h"
#include "render_support.h"
#include "shading_support.h"
#include "support.h"

namespace icr {
namespace {

// Projected solid angle at x (tangent plane z = 0, normal z) of a patch of area `area` at y
// facing the direction -w.
double facing_patch(const double x[2], const double y[3], const double w[3], double area) {
  const double v[3] = {y[0] - x[0], y[1] - x[1], y[2]};
  const double len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  return area * v[2] * (v[0] * w[0] + v[1] * w[1] + v[2] * w[2]) / (len2 * len2);
}

TEST(PatchCurvature, MatchesFiniteDifferences) {
  for (float sin2 : {0.0f, 0.1f, 0.25f, 0.6f, 0.95f})
    for (float phi : {0.0f, 0.7f, 2.5f, 4.0f})
      for (double d : {0.5, 3.0}) {
        const double sin_t = std::sqrt(double(sin2)), cos_t = std::sqrt(1.0 - sin2);
        const double w[3] = {sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
        const double y[3] = {d * w[0], d * w[1], d * w[2]};
        const double area = 1e-3, h = 1e-3 * d;
        auto f = [&](double dx, double dy) {
          const double x[2] = {dx, dy};
          return facing_patch(x, y, w, area);
        };
        const double f0 = f(0, 0);
        const double fxx = (f(h, 0) + f(-h, 0) - 2 * f0) / (h * h);
        const double fyy = (f(0, h) + f(0, -h) - 2 * f0) / (h * h);
        const double fxy = (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4 * h * h);
        const Sym2 k = patch_curvature(sin2, phi);
        const double scale = f0 / (d * d), tolerance = 1e-4 * 16 * scale;
        EXPECT_NEAR(k.xx * scale, fxx, tolerance) << "sin2 " << sin2 << " phi " << phi << " d " << d;
        EXPECT_NEAR(k.yy * scale, fyy, tolerance) << "sin2 " << sin2 << " phi " << phi << " d " << d;
        EXPECT_NEAR(k.xy * scale, fxy, tolerance) << "sin2 " << sin2 << " phi " << phi << " d " << d;
      }
}

// Strata at their centres, all hits at `distance` with radiance `radiance`; then `edit(j, k,
// distance, radiance)` may change any stratum.
template <class Edit>
HemisphereSamples hemisphere(float distance, float radiance, Edit edit, int rays = 4096) {
  HemisphereSamples s = make_hemisphere_samples(rays);
  const int M = s.layout.theta, N = s.layout.phi;
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < N; ++k) {
      const size_t i = size_t(j) * N + k;
      s.sin2[i] = (j + 0.5f) / M;
      s.phi[i] = 2 * kPi * (k + 0.5f) / N;
      float d = distance, L = radiance;
      edit(j, k, d, L);
      s.distance[i] = d;
      s.radiance[i] = Vec3(L);
    }
  return s;
}
HemisphereSamples hemisphere(float distance, float radiance) {
  return hemisphere(distance, radiance, [](int, int, float&, float&) {});
}

TEST(PatchCurvature, UniformHemisphereHasNoSignedCurvature) {
  // A point at the centre of a uniformly bright dome on the floor sees the same irradiance
  // wherever it moves inside: the signed curvatures cancel; their magnitudes do not.
  const HemisphereSamples s = hemisphere(1, 1);
  Sym2 sum, magnitude;
  for (size_t i = 0; i < s.sin2.size(); ++i) {
    const Sym2 k = patch_curvature(s.sin2[i], s.phi[i]), m = patch_curvature_magnitude(s.sin2[i], s.phi[i]);
    sum.xx += k.xx, sum.xy += k.xy, sum.yy += k.yy;
    magnitude.xx += m.xx, magnitude.yy += m.yy;
  }
  EXPECT_NEAR(sum.xx, 0, 1e-3 * magnitude.xx);
  EXPECT_NEAR(sum.yy, 0, 1e-3 * magnitude.yy);
  EXPECT_NEAR(sum.xy, 0, 1e-3 * magnitude.xx);
}

TEST(HessianRadius, SplitSphereGivesItsDistance) {
  for (float d : {0.3f, 2.0f, 50.0f}) EXPECT_NEAR(hessian_radius(hemisphere(d, 1)), d, 0.01 * d);
}

TEST(HessianRadius, ScalesWithDistanceNotRadiance) {
  auto near_half = [](int, int k, float& d, float&) { d = k % 2 ? 4.0f : 1.0f; };
  const float r = hessian_radius(hemisphere(1, 1, near_half));
  EXPECT_NEAR(hessian_radius(hemisphere(1, 7, near_half)), r, 1e-4 * r);
  auto near_half_far = [](int, int k, float& d, float&) { d = k % 2 ? 12.0f : 3.0f; };
  EXPECT_NEAR(hessian_radius(hemisphere(1, 1, near_half_far)), 3 * r, 1e-3 * r);
}

TEST(HessianRadius, NothingSeenGivesNoLimit) {
  auto miss = [](int, int, float& d, float&) { d = INFINITY; };
  EXPECT_GE(hessian_radius(hemisphere(1, 1, miss)), 1e29f);
}

TEST(HessianRadius, AllDarkGivesTheHarmonicMeanDistance) {
  // Every stratum hits a black surface: near ones (0.05) on one half, far ones (2) on the other.
  // The relative bound is 0 there; the radius must still be the hits' harmonic mean (about 0.095),
  // not the unlimited radius of a record that sees nothing (it then covered its lit neighbours).
  auto dark = [](int, int k, float& d, float& L) { d = k % 2 ? 2.0f : 0.05f, L = 0; };
  const float harmonic = 2.0f / (1 / 2.0f + 1 / 0.05f);
  EXPECT_NEAR(hessian_radius(hemisphere(1, 1, dark)), harmonic, 0.02f * harmonic);
}

TEST(HessianRadius, AllDarkOnAFaintDiffuseSurfaceGivesNoLimit) {
  // The same dark hemisphere on a surface whose diffuse part is a remainder (limit_dark false):
  // unlimited, as a record that sees nothing; a lit one keeps its bound either way.
  auto dark = [](int, int k, float& d, float& L) { d = k % 2 ? 2.0f : 0.05f, L = 0; };
  EXPECT_GE(hessian_radius(hemisphere(1, 1, dark), false), 1e29f);
  EXPECT_NEAR(hessian_radius(hemisphere(2, 1), false), hessian_radius(hemisphere(2, 1)), 1e-6f);
}

TEST(FaintDiffuse, MirrorsAndGlassWithARemainderOfKd) {
  Material m;  // diffuse, Kd 0.5
  EXPECT_FALSE(m.faint_diffuse());
  m.kd = Vec3(0.01f), m.ks = Vec3(0.95f), m.kind = SurfaceKind::mirror;  // CornellBox's leftSphere
  EXPECT_TRUE(m.faint_diffuse());
  m.kind = SurfaceKind::dielectric, m.ks = Vec3(0.3f), m.tf = Vec3(0.1f);  // the water
  EXPECT_TRUE(m.faint_diffuse());
  m.kd = Vec3(0.3f);  // glass with a real diffuse part
  EXPECT_FALSE(m.faint_diffuse());
  m.kd = Vec3(0.01f), m.kind = SurfaceKind::diffuse;  // a black glossy plastic: its diffuse term is what it shows
  EXPECT_FALSE(m.faint_diffuse());
}

TEST(HessianRadius, ABlackOccluderCountsAtItsEdges) {
  // A bright wall at distance 10, and a black occluder at 1 covering a patch of the sky.
  const float open = hessian_radius(hemisphere(10, 1));
  auto occluder = [](int j, int k, float& d, float& L) {
    if (j >= 10 && j < 20 && k >= 20 && k < 50) d = 1, L = 0;
  };
  const float occluded = hessian_radius(hemisphere(10, 1, occluder));
  EXPECT_LT(occluded, 0.8f * open);  // 0.96 of it if the occluder counted for nothing
  // The same occluder lit as brightly as the wall counts everywhere, not only at its edges.
  auto lit = [](int j, int k, float& d, float& L) {
    if (j >= 10 && j < 20 && k >= 20 && k < 50) d = 1, L = 1;
  };
  EXPECT_LT(hessian_radius(hemisphere(10, 1, lit)), occluded);
}

class HessianOnCornell : public ::testing::Test {
 protected:
  HemisphereSamples gather(Vec3 p) const { return scene_.gather(p, Vec3(0, 1, 0), 16384); }
  float irradiance(Vec3 p) const { return luminance(scene_.record_at(p, Vec3(0, 1, 0), 16384).irradiance); }
  test::ShadingScene scene_{test::source_dir() / "scenes" / "cornell.json"};
};

TEST_F(HessianOnCornell, BoundsTheMeasuredCurvature) {
  // The record's frame for the normal +y: tangent x along frame.t, y along frame.b.
  const Frame frame(Vec3(0, 1, 0));
  for (Vec3 p : {Vec3(420, 0.01f, 120), Vec3(60, 0.01f, 60), Vec3(278, 0.01f, 500)}) {
    const Sym2 bound = relative_curvature_bound(gather(p));
    const float e = irradiance(p), h = 20;
    for (int axis = 0; axis < 2; ++axis) {
      const Vec3 step = (axis == 0 ? frame.t : frame.b) * h;
      const double measured = (irradiance(p + step) + irradiance(p - step) - 2 * e) / (h * h) / e;
      const double bounded = axis == 0 ? bound.xx : bound.yy;
      std::printf("(%g, %g) axis %d: measured relative curvature %.3g, bound %.3g\n", p.x, p.z, axis, measured, bounded);
      EXPECT_LE(std::fabs(measured), bounded) << "at (" << p.x << ", " << p.z << ") axis " << axis;
    }
  }
}

}  // namespace
}  // namespace icr
