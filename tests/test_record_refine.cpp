/*
 * test_record_refine.cpp: records' extra rays next to bright strata (refine_bright_strata,
 * gi/record_compute.h) against an analytic case: a point on the floor under a small bright
 * patch (0.3 x 0.3 at height 1, diffuse Kd 0.8, lit from below by a sun of radiance 5000 so that
 * its radiance is uniform, kd / pi * E_sun), the rest of the hemisphere black. The indirect
 * irradiance is the patch's radiance times Lambert's polygon integral,
 *   E = L / 2 * sum_i angle(v_i, v_i+1) * (n . unit(v_i x v_i+1)),  v_i = P_i - p.
 * Over 400 records (seeds) at 256 first rays: the refined estimate's mean lies within 4 of its
 * standard errors of E (unbiased), and its RMSE at its mean ray count (first rays plus added)
 * is below uniform sampling's with 1.5 times those rays. The added rays per stratum against
 * the bright neighbour's multiple of the threshold (refine_rays).
 */
#include <gtest/gtest.h>

#include "shading_support.h"
#include "support.h"

namespace icr {
namespace {

const Vec3 kPatch[4] = {{-0.15f, 1, -0.15f}, {0.15f, 1, -0.15f}, {0.15f, 1, 0.15f}, {-0.15f, 1, 0.15f}};

double polygon_integral(Vec3 p, Vec3 n) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = normalize(kPatch[i] - p), b = normalize(kPatch[(i + 1) % 4] - p);
    sum += std::acos(std::clamp(double(dot(a, b)), -1.0, 1.0)) * double(dot(n, normalize(cross(a, b))));
  }
  return std::fabs(sum) / 2;
}

struct Errors {
  double mean = 0, rmse = 0, standard_error = 0, rays = 0;
};

Errors measure(const test::ShadingScene& scene, Vec3 p, int rays, bool refine, double exact) {
  constexpr int kRecords = 400;
  double sum = 0, sum2 = 0, sq_error = 0;
  int added = 0;
  for (int r = 0; r < kRecords; ++r) {
    const HemisphereSamples s = scene.gather(p, Vec3(0, 1, 0), rays, 1000 + uint32_t(r), refine, &added);
    const double e = double(record_from_samples(s, Frame(Vec3(0, 1, 0)), p).irradiance.y);
    sum += e;
    sum2 += e * e;
    sq_error += (e - exact) * (e - exact);
  }
  const double mean = sum / kRecords;
  const HemisphereLayout l = hemisphere_layout(rays);
  return {mean, std::sqrt(sq_error / kRecords), std::sqrt((sum2 / kRecords - mean * mean) / (kRecords - 1)),
          double(l.theta * l.phi) + double(added) / kRecords};
}

TEST(RecordRefine, UnbiasedUnderASmallBrightPatchWithFewerRaysForTheSameError) {
  test::TempDir dir;
  dir.write("patch.obj", "mtllib patch.mtl\nusemtl patch\nv -0.15 1 -0.15\nv 0.15 1 -0.15\nv 0.15 1 0.15\n"
                         "v -0.15 1 0.15\nf 1 2 3\nf 1 3 4\n");
  dir.write("patch.mtl", "newmtl patch\nKd 0.8 0.8 0.8\n");
  const auto file = dir.write("patch.json", R"({
    "camera": {"eye": [0, 0.5, 3], "look_at": [0, 0.5, 0], "fov": 40, "width": 8, "height": 8},
    "meshes": [{"file": "patch.obj"}],
    "sun": {"direction": [0, -1, 0], "angular_radius_deg": 0.27, "radiance": [5000, 5000, 5000]}
  })");
  const test::ShadingScene scene(file);
  const double omega = 2 * kPi * (1 - std::cos(0.27 * kPi / 180));
  const double radiance = 0.8 / kPi * 5000 * omega;  // the patch's, up to the cone's cos ~ 1
  const Vec3 p(0.4f, 0, 0.1f);                          // off to the side: the patch is small and oblique
  const double exact = radiance * polygon_integral(p, Vec3(0, 1, 0));
  const Errors refined = measure(scene, p, 256, true, exact);
  ASSERT_GT(refined.rays, 256);  // it added rays
  EXPECT_NEAR(refined.mean, exact, 4 * refined.standard_error) << "exact " << exact;
  const Errors uniform = measure(scene, p, int(std::ceil(1.5 * refined.rays)), false, exact);
  EXPECT_NEAR(uniform.mean, exact, 4 * uniform.standard_error);
  EXPECT_LT(refined.rmse, uniform.rmse) << "refined " << refined.rmse << " at " << refined.rays << " rays, uniform "
                                        << uniform.rmse << " at " << uniform.rays;
}

TEST(RecordRefine, RaysGrowWithTheBrightNeighbour) {
  // None at or under the threshold, one per whole multiple of it above, up to kRefineRays.
  EXPECT_EQ(refine_rays(0.5), 0);
  EXPECT_EQ(refine_rays(1.0), 0);
  EXPECT_EQ(refine_rays(1.5), 1);
  EXPECT_EQ(refine_rays(2.5), 2);
  EXPECT_EQ(refine_rays(100.0), kRefineRays);
  EXPECT_EQ(refine_rays(std::nan("")), 0);
}

}  // namespace
}  // namespace icr
