/*
 * test_lobe_light.cpp: multiple importance sampling at a glossy vertex (light/lobe_light.h).
 * A point on a glossy plane (normalized Phong lobe, ks 0.5, exponent 10) whose mirror direction
 * points at the light:
 * - under a 0.8 x 0.8 quad light at height 1, and under a sun of 6 degrees' radius with a sky
 *   (where neither strategy alone is good everywhere): the MIS estimate, light sampling alone
 *   and lobe sampling alone agree converged (means within 1% over 512 x 512 stratified samples),
 *   and MIS has the lowest per-sample variance of the three;
 * - under the real sun (0.27 degrees, radiance 70000) and the sky: no MIS sample exceeds the
 *   bound that the power heuristic gives, L_sun f_max Omega_sun (light half) + L_sun f_max
 *   Omega_sun / 2 (lobe half, p_lobe / (p_lobe^2 + p_sun^2) <= 1 / (2 p_sun)) + the sky's
 *   L_sky (pi f_max + ks (N + 2) / (N + 1)), while lobe sampling alone does (its samples that
 *   reach the disc carry L_sun ks (N + 2) / (N + 1) cos, the firefly).
 */
#include <gtest/gtest.h>

#include "accel/accel.h"
#include "light/lobe_light.h"
#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

const Vec3 kWo = normalize(Vec3(-0.5f, 1, 0));  // mirrored about +y: towards (0.5, 1, 0)
const PhongLobe kLobe{Vec3(0.5f), 10};

struct Estimate {
  double mean = 0, variance = 0, max = 0;
};

// The mean, per-sample variance and largest value of `side`^2 samples of one technique, the
// light's and the lobe's (u, v) stratified on a side x side grid (each sample still uniform).
Estimate estimate(const Lights& lights, const Accel& accel, LobeTechnique technique, int side) {
  SurfacePoint sp;
  sp.p = Vec3(0);
  sp.ng = sp.ns = Vec3(0, 1, 0);
  Rng rng(29);
  RayCounts counts;
  const int n = side * side;
  double sum = 0, sum2 = 0, max = 0;
  for (int i = 0; i < n; ++i) {
    const float su = float(i % side), sv = float(i / side);
    const LightSample s{(su + rng.uniform()) / side, (sv + rng.uniform()) / side, rng.uniform()};
    const float u = (su + rng.uniform()) / side, v = (sv + rng.uniform()) / side;
    const double y = luminance(lobe_direct(lights, accel, kLobe, sp, kWo, s, u, v, counts, technique));
    sum += y;
    sum2 += y * y;
    max = std::max(max, y);
  }
  const double mean = sum / n;
  return {mean, (sum2 / n - mean * mean) * n / (n - 1), max};
}

std::filesystem::path write_scene(const test::TempDir& dir, const std::string& lights) {
  dir.write("ground.obj", "v -1 -10 -1\nv 1 -10 -1\nv 0 -10 1\nf 1 3 2\n");  // below the plane, out of every ray's way
  return dir.write("scene.json", R"({
    "camera": {"eye": [0, 0.5, 3], "look_at": [0, 0.5, 0], "fov": 40, "width": 8, "height": 8},
    "meshes": [{"file": "ground.obj"}], )" + lights + "}");
}

void expect_agreement(const std::string& lights_json) {
  test::TempDir dir;
  const SceneDesc desc = test::load_desc(write_scene(dir, lights_json));
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  const Estimate mis = estimate(lights, accel, LobeTechnique::mis, 512);
  const Estimate light = estimate(lights, accel, LobeTechnique::light_only, 512);
  const Estimate lobe = estimate(lights, accel, LobeTechnique::lobe_only, 512);
  ASSERT_GT(mis.mean, 0);
  EXPECT_NEAR(light.mean / mis.mean, 1.0, 0.01);
  EXPECT_NEAR(lobe.mean / mis.mean, 1.0, 0.01);
  EXPECT_LT(mis.variance, light.variance);
  EXPECT_LT(mis.variance, lobe.variance);
}

TEST(LobeLight, QuadLightMisAgreesWithEachStrategyAndHasLessVariance) {
  // Centred on the mirror direction, facing down: about 36 degrees across, the lobe's width.
  expect_agreement(R"("quad_lights": [{"corner": [0.1, 1, -0.4], "edge_u": [0.8, 0, 0], "edge_v": [0, 0, 0.8],
                      "radiance": [40, 40, 40]}])");
}

TEST(LobeLight, SunAndSkyMisAgreesWithEachStrategyAndHasLessVariance) {
  expect_agreement(R"("sun": {"direction": [0.5, 1, 0], "angular_radius_deg": 6, "radiance": [300, 300, 300]},
                      "sky": {"radiance": [0.5, 0.5, 0.5]})");
}

TEST(LobeLight, TheSunSeenThroughALobeStaysWithinTheHeuristicsBound) {
  test::TempDir dir;
  const SceneDesc desc = test::load_desc(write_scene(dir, R"("sun": {"direction": [0.5, 1, 0], "angular_radius_deg": 0.27,
      "radiance": [70000, 70000, 70000]}, "sky": {"radiance": [0.5, 0.5, 0.5]})"));
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  const double n_exp = kLobe.exponent, ks = kLobe.ks.x;
  const double f_max = ks * (n_exp + 2) / (2 * kPi);
  const double omega = 2 * kPi * (1 - std::cos(0.27 * kPi / 180));
  const double bound = 70000 * f_max * omega * 1.5 + 0.5 * (kPi * f_max + ks * (n_exp + 2) / (n_exp + 1));
  const Estimate mis = estimate(lights, accel, LobeTechnique::mis, 256);
  const Estimate lobe = estimate(lights, accel, LobeTechnique::lobe_only, 256);
  EXPECT_LE(mis.max, bound);
  EXPECT_GT(lobe.max, 100 * bound);  // the firefly that the bound rules out
  // The sun's disc is small: what the lobe reflects of it is L_sun Omega f cos at the mirror
  // direction, to 1%; the sky adds at most its albedo's share, L_sky ks.
  const double sun = 70000 * omega * f_max * double(dot(Vec3(0, 1, 0), normalize(Vec3(0.5f, 1, 0))));
  EXPECT_GT(mis.mean, 0.99 * sun);
  EXPECT_LT(mis.mean, 1.01 * sun + 0.5 * ks);
}

}  // namespace
}  // namespace icr
