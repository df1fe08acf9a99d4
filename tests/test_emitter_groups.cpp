/*
 * test_emitter_groups.cpp: grouping emissive triangles into emitters and choosing among them
 * (light/emitter_groups.h): groups follow connectivity, the choice never takes a group that
 * cannot light the point, its probabilities sum to 1, and choose() picks each group as often
 * as probability() says; choose() and probability() weigh the groups in columns exactly as the
 * one-group reference weight() does.
 */
#include <gtest/gtest.h>

#include <numeric>

#include "core/rng.h"
#include "light/emitter_groups.h"
#include "light_support.h"
#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

// Two one-sided quads facing down at y = 1 and y = 3, and a ball light at (4, 2, 0).
struct ThreeLights {
  test::TempDir dir;
  test::BallLight ball = test::ball_light_obj({4, 2, 0}, 0.5f);
  SceneDesc desc;
  Scene scene;
  ThreeLights() {
    dir.write("ball.obj", ball.obj);
    dir.write("ball.mtl", "newmtl lamp\nKd 0 0 0\nKe 20 20 20\n");
    dir.write("floor.obj", "v -10 0 -10\nv 10 0 -10\nv 10 0 10\nv -10 0 10\nf 1 3 2\nf 1 4 3\n");
    const auto file = dir.write("three.json", R"({
      "camera": {"eye": [0, 0.5, 3], "look_at": [0, 0.5, 0], "fov": 40, "width": 8, "height": 8},
      "meshes": [{"file": "floor.obj"}, {"file": "ball.obj"}],
      "quad_lights": [{"corner": [-0.5, 1, -0.5], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "radiance": [3, 3, 3]},
                      {"corner": [-3.5, 3, -0.5], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "radiance": [9, 9, 9]}]
    })");
    desc = test::load_desc(file);
    scene = load_scene(desc);
  }
};

TEST(EmitterGroups, GroupsFollowConnectivityAndShape) {
  const ThreeLights s;
  const EmitterGroups groups(s.scene);
  ASSERT_EQ(groups.groups().size(), 3u);
  size_t flat = 0, cone = 0, triangles = 0;
  for (uint32_t g = 0; g < groups.groups().size(); ++g) {
    const EmitterGroup& group = groups.groups()[g];
    flat += group.flat;
    cone += group.cone_sampled;
    triangles += group.count;
    float pmf_sum = 0;
    for (uint32_t i = group.first; i < group.first + group.count; ++i) {
      const auto& t = groups.triangles()[i];
      EXPECT_EQ(groups.group_of(t.tri), g);
      pmf_sum += t.pmf;
      for (int c = 0; c < 3; ++c) EXPECT_LE(length(s.scene.vertex(t.tri, c) - group.center), group.radius);
    }
    EXPECT_NEAR(pmf_sum, 1.0f, 1e-5f);
    EXPECT_EQ(groups.triangles()[group.first + group.count - 1].cdf, 1.0f);
    EXPECT_EQ(group.count, group.flat ? 2u : s.ball.triangles.size());
    EXPECT_EQ(group.cone_sampled, !group.flat);
  }
  EXPECT_EQ(flat, 2u);
  EXPECT_EQ(cone, 1u);
  EXPECT_EQ(triangles, s.ball.triangles.size() + 4);
  EXPECT_EQ(groups.group_of(0), EmitterGroups::kNone);  // the floor
}

TEST(EmitterGroups, ProbabilitiesSumToOneAndSkipWhatCannotLight) {
  const ThreeLights s;
  const EmitterGroups groups(s.scene);
  Rng rng(5);
  int zeros = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(rng.uniform() * 12 - 6, rng.uniform() * 4, rng.uniform() * 6 - 3);
    const Vec3 n = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    float sum = 0;
    for (uint32_t g = 0; g < 3; ++g) {
      const EmitterGroup& group = groups.groups()[g];
      const float pg = groups.probability(g, p, n);
      sum += pg;
      if (pg > 0) continue;
      // Zero only where the group truly cannot light p: flat and facing away, or no corner of
      // any of its triangles above the tangent plane.
      bool corner_above = false;
      for (uint32_t t = group.first; t < group.first + group.count; ++t)
        for (int c = 0; c < 3; ++c)
          corner_above |= dot(s.scene.vertex(groups.triangles()[t].tri, c) - p, n) > 0;
      const bool behind = group.flat && dot(group.plane_normal, p) <= group.plane_offset;
      EXPECT_TRUE(behind || !corner_above) << "group " << g << " got no chance at a point it can light";
      ++zeros;
    }
    if (sum > 0) {
      EXPECT_NEAR(sum, 1.0f, 1e-5f);
    }
  }
  EXPECT_GT(zeros, 500) << "the points should often face away from some group";
}

TEST(EmitterGroups, ChoiceFrequenciesMatchProbabilities) {
  const ThreeLights s;
  const EmitterGroups groups(s.scene);
  // Between the quads (above the lower one, so it is behind its plane) with all three above.
  const Vec3 p(0, 2, 0), n = normalize(Vec3(0.2f, 1, 0));
  uint32_t lower_quad = EmitterGroups::kNone;
  for (uint32_t g = 0; g < 3; ++g)
    if (groups.groups()[g].flat && groups.groups()[g].center.y < 1.5f) lower_quad = g;
  ASSERT_NE(lower_quad, EmitterGroups::kNone);
  ASSERT_EQ(groups.probability(lower_quad, p, n), 0.0f) << "the lower quad is behind the point";
  constexpr int kPicks = 200000;
  int count[3] = {};
  Rng rng(9);
  for (int i = 0; i < kPicks; ++i) {
    const GroupChoice c = groups.choose(p, n, rng.uniform());
    ASSERT_LT(c.group, 3u);
    ASSERT_GE(c.pick, 0.0f);
    ASSERT_LT(c.pick, 1.0f);
    EXPECT_FLOAT_EQ(c.probability, groups.probability(c.group, p, n));
    ++count[c.group];
  }
  for (uint32_t g = 0; g < 3; ++g) {
    const double pg = groups.probability(g, p, n);
    const double sigma = std::sqrt(kPicks * pg * (1 - pg));
    EXPECT_NEAR(count[g], kPicks * pg, 4 * sigma + 1) << "group " << g;
    if (pg == 0) {
      EXPECT_EQ(count[g], 0) << "a group that cannot light the point was chosen";
    }
  }
}

TEST(EmitterGroups, ColumnsWeighAsTheOneGroupReferenceBitForBit) {
  const ThreeLights s;
  const EmitterGroups groups(s.scene);
  Rng rng(11);
  int zeros = 0, positives = 0;
  for (int i = 0; i < 4000; ++i) {
    // Some points on the quads' planes (y = 1, y = 3), where the facing test decides on equality.
    const float y = i % 4 == 0 ? 1.0f : i % 4 == 1 ? 3.0f : rng.uniform() * 4;
    const Vec3 p(rng.uniform() * 12 - 6, y, rng.uniform() * 6 - 3);
    const Vec3 n = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    float total = 0;
    for (uint32_t g = 0; g < 3; ++g) total += groups.weight(g, p, n);
    const GroupChoice c = groups.choose(p, n, rng.uniform());
    if (!(total > 0)) {
      EXPECT_EQ(c.probability, 0.0f);
      continue;
    }
    for (uint32_t g = 0; g < 3; ++g) {
      const float expected = groups.weight(g, p, n) / total;
      ASSERT_EQ(groups.probability(g, p, n), expected) << "group " << g << " at point " << i;
      (expected > 0 ? positives : zeros) += 1;
    }
    ASSERT_EQ(c.probability, groups.weight(c.group, p, n) / total) << "point " << i;
  }
  EXPECT_GT(zeros, 1000);
  EXPECT_GT(positives, 1000);
  // The reference itself: power over the squared distance to the centre, above a quad.
  const EmitterGroup& quad = groups.groups()[0].flat ? groups.groups()[0] : groups.groups()[1];
  const uint32_t q = groups.groups()[0].flat ? 0 : 1;
  const Vec3 below = quad.center - Vec3(0, 2, 0);
  EXPECT_EQ(groups.weight(q, below, {0, 1, 0}), float(quad.power / double(dot(quad.center - below, quad.center - below))));
}

TEST(EmitterGroups, NoGroupCanLightAPointFacingAwayFromAll) {
  const ThreeLights s;
  const EmitterGroups groups(s.scene);
  // Under the lower quad, facing down: the quads are behind its tangent plane, the ball too.
  const Vec3 p(0, 0.5f, 0), n(0, -1, 0);
  EXPECT_EQ(groups.choose(p, n, 0.5f).probability, 0.0f);
}

TEST(EmitterGroups, ManySeparateEmittersAreChosenByPowerAlone) {
  test::TempDir dir;
  std::string obj = "mtllib lamps.mtl\nusemtl lamp\n";
  const int lamps = int(EmitterGroups::kWeighedGroups) + 6;
  for (int i = 0; i < lamps; ++i) {
    const float x = float(i) * 2, size = 0.1f + 0.01f * float(i);
    obj += "v " + std::to_string(x) + " 1 0\nv " + std::to_string(x + size) + " 1 0\nv " + std::to_string(x) + " 1 " +
           std::to_string(size) + "\n";
    obj += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 3) + " " + std::to_string(3 * i + 2) + "\n";
  }
  const auto file = test::write_lamp_scene(dir, "lamps", obj, "1 1 1");
  const SceneDesc desc = test::load_desc(file);
  const Scene scene = load_scene(desc);
  const EmitterGroups groups(scene);
  ASSERT_EQ(groups.groups().size(), size_t(lamps));
  double total_power = 0;
  for (const EmitterGroup& g : groups.groups()) total_power += g.power;
  float sum = 0;
  for (uint32_t g = 0; g < groups.groups().size(); ++g) {
    const float pg = groups.probability(g, {0, 0, 0}, {0, 1, 0});
    EXPECT_NEAR(pg, groups.groups()[g].power / total_power, 1e-5);
    sum += pg;
  }
  EXPECT_NEAR(sum, 1.0f, 1e-5f);
}

}  // namespace
}  // namespace icr
