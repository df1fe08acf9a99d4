/*
 * test_direct_lighting.cpp: the renderer's direct-lighting estimator on the benchmark Cornell
 * box against Lambert's analytic irradiance from a uniformly emitting polygon:
 *   E(p, n) = L / 2 * sum_i angle(v_i, v_i+1) * (n . unit(v_i x v_i+1)),  v_i = P_i - p,
 * at points that see the whole light unoccluded: the Cornell quad (sampled by area), and a
 * tessellated sphere light (sampled in its bounding cone; the expected value sums the formula
 * over the triangles facing the point). Tolerance: 0.5% with 65,536 stratified samples (the
 * estimator's standard error there is below 0.1%).
 */
#include <gtest/gtest.h>

#include "accel/accel.h"
#include "core/sampling.h"
#include "light/lights.h"
#include "light_support.h"
#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

const Vec3 kLight[4] = {{343, 548.3f, 332}, {213, 548.3f, 332}, {213, 548.3f, 227}, {343, 548.3f, 227}};
const Vec3 kRadiance{17, 12, 4};

Vec3 lambert_polygon_irradiance(Vec3 p, Vec3 n, const Vec3* polygon = kLight, Vec3 radiance = kRadiance, int corners = 4) {
  double sum = 0;
  for (int i = 0; i < corners; ++i) {
    const Vec3 a = normalize(polygon[i] - p), b = normalize(polygon[(i + 1) % corners] - p);
    const double angle = std::acos(std::clamp(double(dot(a, b)), -1.0, 1.0));
    sum += angle * double(dot(n, normalize(cross(a, b))));
  }
  return radiance * float(std::fabs(sum) / 2);
}

Vec3 estimated_irradiance(const Lights& lights, Vec3 p, Vec3 n) {
  constexpr int side = 256;
  RayCounts counts;
  Rng rng(17);
  Vec3 sum(0);
  for (int i = 0; i < side * side; ++i) {
    const LightSample s{(float(i % side) + rng.uniform()) / side, (float(i / side) + rng.uniform()) / side, rng.uniform()};
    sum += lights.irradiance(p, n, n, s, counts);
  }
  return sum / float(side * side);
}

TEST(DirectLighting, CornellMatchesLambertsPolygonFormula) {
  const SceneDesc desc = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  struct Case {
    Vec3 p, n;
  };
  const Case cases[] = {
      {{278, 400, 280}, {0, 1, 0}},                       // in the air under the light
      {{278, 300, 100}, normalize(Vec3(0, 1, 0.5f))},     // tilted towards the light
      {{450, 0.0f, 100}, {0, 1, 0}},                      // the floor, in front of the blocks
      {{100, 500, 500}, normalize(Vec3(1, 0.2f, -1))},    // grazing
      {{5, 300, 280}, {1, 0, 0}},                         // next to the green wall
  };
  for (const Case& c : cases) {
    const Vec3 expected = lambert_polygon_irradiance(c.p, c.n);
    const Vec3 got = estimated_irradiance(lights, c.p, c.n);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got[ch], expected[ch], 0.005f * expected[ch]) << "at (" << c.p.x << ", " << c.p.y << ", " << c.p.z << ")";
  }
}

TEST(DirectLighting, PointsFacingAwayOrShadowedGetNoLight) {
  const SceneDesc desc = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  // Facing down, under the light: the light is behind the surface.
  EXPECT_EQ(max_component(estimated_irradiance(lights, {278, 400, 280}, {0, -1, 0})), 0.0f);
  // Above the light (between it and the ceiling): the light is one-sided and emits downwards.
  EXPECT_EQ(max_component(estimated_irradiance(lights, {278, 548.6f, 280}, {0, -1, 0})), 0.0f);
  // Inside the tall block's shadow volume: the floor under the block.
  EXPECT_EQ(max_component(estimated_irradiance(lights, {370, 0.5f, 350}, {0, 1, 0})), 0.0f);
}

// Ray offsets grow with the scene's coordinates; a shadow ray must still stop short of the
// light it aims at, or a point close to a light in a large scene is shadowed by the light itself.
TEST(DirectLighting, NoSelfShadowingNearALightInALargeScene) {
  test::TempDir dir;
  dir.write("floor.obj", "v -100 0 -100\nv 100 0 -100\nv 100 0 100\nv -100 0 100\nf 1 3 2\nf 1 4 3\n");
  const auto file = dir.write("big.json", R"({
    "camera": {"eye": [0, 0.5, 3], "look_at": [0, 0.5, 0], "fov": 40, "width": 8, "height": 8},
    "meshes": [{"file": "floor.obj", "default_kd": [0.5, 0.5, 0.5]}],
    "quad_lights": [{"corner": [-0.5, 1, -0.5], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "radiance": [3, 3, 3]}]
  })");
  const SceneDesc desc = test::load_desc(file);
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  const Vec3 quad[4] = {{-0.5f, 1, -0.5f}, {-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f}};
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(0.3f, 0, -0.2f), Vec3(0.2f, 0.5f, 0)}) {
    const Vec3 expected = lambert_polygon_irradiance(p, {0, 1, 0}, quad, Vec3(3));
    const Vec3 got = estimated_irradiance(lights, p, {0, 1, 0});
    EXPECT_NEAR(got.y, expected.y, 0.005f * expected.y) << "at height " << p.y;
  }
}

// A sphere light seen from points that have all of it above their tangent plane, far (a narrow
// cone) and near (a wide one).
TEST(DirectLighting, SphereLightMatchesLambertsFormulaOverItsTriangles) {
  test::TempDir dir;  // the light alone: a large scene's ray offsets would move the points
  const Vec3 centre(0, 2, 0);
  const test::BallLight ball = test::ball_light_obj(centre, 0.4f);
  const auto file = test::write_lamp_scene(dir, "ball", ball.obj, "5 4 3");
  const SceneDesc desc = test::load_desc(file);
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  ASSERT_EQ(lights.emitter_triangles(), ball.triangles.size());
  ASSERT_EQ(lights.emitter_groups().groups().size(), 1u);
  ASSERT_TRUE(lights.emitter_groups().groups()[0].cone_sampled);
  struct Case {
    Vec3 p, n;
  };
  const Case cases[] = {
      {{0, -40, 0}, {0, 1, 0}},                                // far below: 3e-4 sr
      {{0, 0, 0}, {0, 1, 0}},                                  // below, facing it
      {{1.5f, 1.0f, 0.5f}, normalize(Vec3(-1, 0.6f, -0.2f))},  // to the side, tilted towards it
      {{0.3f, 2.0f, 0.7f}, normalize(Vec3(-0.3f, 0, -0.7f))},  // close to it: a wide cone
  };
  for (const Case& c : cases) {
    Vec3 expected(0);
    for (const auto& t : ball.triangles) {
      if (dot(cross(t[1] - t[0], t[2] - t[0]), c.p - t[0]) <= 0) continue;  // faces away: dark
      for (const Vec3& v : t) ASSERT_GT(dot(c.n, v - c.p), 0) << "the case must see all the triangles facing it";
      expected += lambert_polygon_irradiance(c.p, c.n, t.data(), Vec3(5, 4, 3), 3);
    }
    const Vec3 got = estimated_irradiance(lights, c.p, c.n);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got[ch], expected[ch], 0.005f * expected[ch]) << "at (" << c.p.x << ", " << c.p.y << ", " << c.p.z << ")";
  }
}

}  // namespace
}  // namespace icr
