/*
 * test_accel.cpp: Accel::intersect_coherent, the camera rays' Embree streams, finds what
 * Accel::intersect finds one ray at a time: the same triangle, distance and barycentrics for
 * every ray of a camera's jittered grid and of a fan of incoherent rays from one point (the
 * stream must be right for any rays, only slower), on the Cornell box and, where the shared
 * scenes are present, on veach-bidir with its cut-out material; invalid rays are neither cast
 * nor counted.
 */
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "accel/accel.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "render_support.h"
#include "scene/camera.h"
#include "support.h"

namespace icr {
namespace {

std::vector<RayQuery> camera_grid(const Camera& camera, int columns, int rows) {
  std::vector<RayQuery> rays;
  Rng rng(17);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < columns; ++x) {
      const float px = (float(x) + rng.uniform()) * float(camera.width()) / float(columns);
      const float py = (float(y) + rng.uniform()) * float(camera.height()) / float(rows);
      rays.push_back(RayQuery{camera.eye(), camera.direction(px, py), 1e30f, false, Hit{}});
    }
  return rays;
}

// Uniform directions over the sphere from `origin`: neighbours in the list point anywhere.
std::vector<RayQuery> fan(Vec3 origin, int count) {
  std::vector<RayQuery> rays;
  Rng rng(29);
  for (int i = 0; i < count; ++i) {
    const Vec3 d = uniform_cone(rng.uniform(), rng.uniform(), -1.0f);
    rays.push_back(RayQuery{origin, d, 1e30f, false, Hit{}});
  }
  return rays;
}

void expect_stream_matches_single_rays(const std::filesystem::path& scene_file, bool cutouts) {
  const SceneDesc desc = test::load_desc(scene_file);
  const Scene scene = load_scene(desc);
  ASSERT_EQ(scene.has_cutouts(), cutouts);
  const Accel accel(scene);
  const Camera camera(desc.camera);
  std::vector<RayQuery> rays = camera_grid(camera, 61, 41);  // 2501: ten runs, the last one short
  const std::vector<RayQuery> spread = fan(0.5f * (scene.bounds.lo + scene.bounds.hi), 700);
  rays.insert(rays.end(), spread.begin(), spread.end());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  rays.insert(rays.begin() + 300, RayQuery{camera.eye(), Vec3(nan, 0, 1), 1e30f, true, Hit{}});
  rays.insert(rays.begin() + 301, RayQuery{camera.eye(), Vec3(0), 1e30f, true, Hit{}});

  RayCounts streamed, single;
  accel.intersect_coherent(rays, RayKind::primary, streamed);
  EXPECT_EQ(streamed.by_kind[int(RayKind::primary)], rays.size() - 2) << "the two invalid rays are not cast";
  size_t hits = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    Hit hit;
    const bool found = accel.intersect(rays[i].origin, rays[i].dir, rays[i].tfar, hit, RayKind::primary, single);
    ASSERT_EQ(rays[i].found, found) << "ray " << i;
    if (!found) continue;
    ++hits;
    ASSERT_EQ(rays[i].hit.tri, hit.tri) << "ray " << i;
    EXPECT_NEAR(rays[i].hit.t, hit.t, 1e-5f * hit.t) << "ray " << i;
    EXPECT_NEAR(rays[i].hit.b1, hit.b1, 1e-5f) << "ray " << i;
    EXPECT_NEAR(rays[i].hit.b2, hit.b2, 1e-5f) << "ray " << i;
  }
  EXPECT_EQ(single.by_kind[int(RayKind::primary)], streamed.by_kind[int(RayKind::primary)]);
  EXPECT_GT(hits, rays.size() / 2) << "most rays should hit something";
}

TEST(AccelStream, CoherentStreamFindsWhatSingleRaysFindOnTheCornellBox) {
  expect_stream_matches_single_rays(test::source_dir() / "scenes" / "cornell.json", false);
}

TEST(AccelStream, CoherentStreamSeesCutOutsAsSingleRaysDo) {
  if (test::shared_scenes().empty()) GTEST_SKIP() << "../shared/scenes is absent: veach-bidir unavailable";
  expect_stream_matches_single_rays(test::source_dir() / "scenes" / "veach-bidir.json", true);
}

}  // namespace
}  // namespace icr
