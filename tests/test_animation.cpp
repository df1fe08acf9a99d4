/*
 * test_animation.cpp: the camera paths of --frames F (render/animation.h) and the numbered
 * frame names.
 *  - orbit: the eye turns about the up axis through the look-at point, frame f of F at
 *    360 f / F degrees: every frame keeps the eye's distance to look_at and its height along
 *    up; frame 0 is the scene camera, frame F/4 a quarter turn (horizontal offset perpendicular
 *    to frame 0's, same length), F/2 the opposite side, all turning one way; look_at, up, fov
 *    and image size never change.
 *  - keyframes: spread evenly over the frames, first frame = first key, last frame = last key,
 *    keys in between at their frames, linear interpolation between (exact at midpoints of
 *    dyadic values).
 *  - frame_path: "_NNNN" (from 1) before the extension for several frames, the name as given
 *    for one.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render/animation.h"

namespace icr {
namespace {

SceneDesc orbit_scene() {
  SceneDesc desc;
  desc.camera.eye = {7, 4, -3};
  desc.camera.look_at = {1, 2, 3};
  desc.camera.up = {0.5f, 2, 0};  // tilted and not unit length: the axis is its direction
  desc.camera.vfov_deg = 50;
  desc.camera.width = 320;
  desc.camera.height = 200;
  return desc;
}

void expect_same_view_settings(const CameraDesc& c, const CameraDesc& scene) {
  EXPECT_EQ(c.look_at.x, scene.look_at.x);
  EXPECT_EQ(c.look_at.y, scene.look_at.y);
  EXPECT_EQ(c.look_at.z, scene.look_at.z);
  EXPECT_EQ(c.up.x, scene.up.x);
  EXPECT_EQ(c.up.y, scene.up.y);
  EXPECT_EQ(c.up.z, scene.up.z);
  EXPECT_EQ(c.vfov_deg, scene.vfov_deg);
  EXPECT_EQ(c.width, scene.width);
  EXPECT_EQ(c.height, scene.height);
}

void expect_vec_eq(Vec3 got, Vec3 want, const std::string& what) {
  EXPECT_EQ(got.x, want.x) << what;
  EXPECT_EQ(got.y, want.y) << what;
  EXPECT_EQ(got.z, want.z) << what;
}

TEST(Orbit, KeepsDistanceAndHeight) {
  const SceneDesc desc = orbit_scene();
  const Vec3 axis = normalize(desc.camera.up);
  const Vec3 offset0 = desc.camera.eye - desc.camera.look_at;
  const float distance = length(offset0), height = dot(offset0, axis);
  for (int frames : {1, 4, 7, 48}) {
    for (int f = 0; f < frames; ++f) {
      const CameraDesc c = camera_for_frame(desc, f, frames, true);
      const Vec3 offset = c.eye - c.look_at;
      EXPECT_NEAR(length(offset), distance, 1e-5f * distance) << "frame " << f << " of " << frames;
      EXPECT_NEAR(dot(offset, axis), height, 1e-5f * distance) << "frame " << f << " of " << frames;
      expect_same_view_settings(c, desc.camera);
    }
  }
}

TEST(Orbit, FrameZeroIsTheSceneCamera) {
  const SceneDesc desc = orbit_scene();
  for (int frames : {1, 2, 100}) {
    const CameraDesc c = camera_for_frame(desc, 0, frames, true);
    const float tol = 1e-6f * length(desc.camera.eye - desc.camera.look_at);
    EXPECT_NEAR(c.eye.x, desc.camera.eye.x, tol);
    EXPECT_NEAR(c.eye.y, desc.camera.eye.y, tol);
    EXPECT_NEAR(c.eye.z, desc.camera.eye.z, tol);
    expect_same_view_settings(c, desc.camera);
  }
}

TEST(Orbit, QuarterAndHalfTurns) {
  const SceneDesc desc = orbit_scene();
  const Vec3 axis = normalize(desc.camera.up);
  auto horizontal = [&](const CameraDesc& c) {
    const Vec3 o = c.eye - c.look_at;
    return o - axis * dot(o, axis);
  };
  constexpr int kFrames = 40;
  const Vec3 h0 = horizontal(camera_for_frame(desc, 0, kFrames, true));
  const float r2 = dot(h0, h0);
  ASSERT_GT(r2, 1.0f);
  float sense = 0;
  for (int start : {0, kFrames / 4, kFrames / 2, 3 * kFrames / 4}) {
    const Vec3 a = horizontal(camera_for_frame(desc, start, kFrames, true));
    const Vec3 b = horizontal(camera_for_frame(desc, start + kFrames / 4, kFrames, true));  // start + F/4 = F: full turn
    // A quarter turn: perpendicular, same length, and the turn about the axis always one way.
    EXPECT_NEAR(dot(a, b), 0.0f, 1e-5f * r2) << "from frame " << start;
    EXPECT_NEAR(dot(b, b), r2, 1e-5f * r2) << "from frame " << start;
    const float turn = dot(cross(a, b), axis) / r2;  // sin of the angle about the axis
    EXPECT_NEAR(std::fabs(turn), 1.0f, 1e-5f) << "from frame " << start;
    if (sense == 0) sense = turn;
    EXPECT_GT(turn * sense, 0.0f) << "from frame " << start;
  }
  // Half a turn: the opposite side.
  const Vec3 half = horizontal(camera_for_frame(desc, kFrames / 2, kFrames, true));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(half[k], -h0[k], 1e-5f * std::sqrt(r2));
  // Each frame advances 360 / F degrees.
  for (int f = 0; f + 1 < kFrames; ++f) {
    const Vec3 a = horizontal(camera_for_frame(desc, f, kFrames, true));
    const Vec3 b = horizontal(camera_for_frame(desc, f + 1, kFrames, true));
    EXPECT_NEAR(std::atan2(dot(cross(a, b), axis) * (sense > 0 ? 1.0f : -1.0f), dot(a, b)), 2 * kPi / kFrames, 1e-5f)
        << "frame " << f;
  }
}

TEST(Orbit, WinsOverKeyframes) {
  SceneDesc desc = orbit_scene();
  desc.camera_path = {{Vec3(100, 0, 0), Vec3(0), Vec3(0, 1, 0)}, {Vec3(0, 0, 100), Vec3(0), Vec3(0, 1, 0)}};
  const CameraDesc c = camera_for_frame(desc, 0, 10, true);
  EXPECT_NEAR(length(c.eye - desc.camera.eye), 0.0f, 1e-5f);
  expect_same_view_settings(c, desc.camera);
}

SceneDesc keyed_scene() {
  SceneDesc desc;
  desc.camera.eye = {0, 0, -10};
  desc.camera.look_at = {0, 0, 0};
  desc.camera.vfov_deg = 30;
  desc.camera.width = 64;
  desc.camera.height = 48;
  // Dyadic values: midpoints are exact in binary floating point.
  desc.camera_path = {{Vec3(0, 1, -8), Vec3(0, 0, 0), Vec3(0, 1, 0)},
                      {Vec3(4, 1, -4), Vec3(1, 0.5f, 0), Vec3(0.25f, 1, 0)},
                      {Vec3(8, 3, 0), Vec3(2, 0.5f, -2), Vec3(0, 1, 0.5f)}};
  return desc;
}

Vec3 midpoint(Vec3 a, Vec3 b) { return (a + b) * 0.5f; }

TEST(Keyframes, EndpointsAndInnerKeysAreExact) {
  const SceneDesc desc = keyed_scene();
  const auto& k = desc.camera_path;
  // 5 frames over 3 keys: frames 0, 2, 4 are the keys.
  for (auto [frame, key] : {std::pair{0, 0}, {2, 1}, {4, 2}}) {
    const CameraDesc c = camera_for_frame(desc, frame, 5, false);
    const std::string what = "frame " + std::to_string(frame);
    expect_vec_eq(c.eye, k[size_t(key)].eye, what + " eye");
    expect_vec_eq(c.look_at, k[size_t(key)].look_at, what + " look_at");
    expect_vec_eq(c.up, k[size_t(key)].up, what + " up");
    EXPECT_EQ(c.vfov_deg, desc.camera.vfov_deg);
    EXPECT_EQ(c.width, desc.camera.width);
    EXPECT_EQ(c.height, desc.camera.height);
  }
  // Any frame count: the first and last frames are the first and last keys.
  for (int frames : {2, 3, 6, 17, 100}) {
    expect_vec_eq(camera_for_frame(desc, 0, frames, false).eye, k.front().eye, "first of " + std::to_string(frames));
    expect_vec_eq(camera_for_frame(desc, frames - 1, frames, false).eye, k.back().eye, "last of " + std::to_string(frames));
    expect_vec_eq(camera_for_frame(desc, frames - 1, frames, false).look_at, k.back().look_at, "last look_at");
    expect_vec_eq(camera_for_frame(desc, frames - 1, frames, false).up, k.back().up, "last up");
  }
}

TEST(Keyframes, MidpointsInterpolateLinearly) {
  const SceneDesc desc = keyed_scene();
  const auto& k = desc.camera_path;
  for (auto [frame, a] : {std::pair{1, 0}, {3, 1}}) {
    const CameraDesc c = camera_for_frame(desc, frame, 5, false);
    const std::string what = "frame " + std::to_string(frame);
    expect_vec_eq(c.eye, midpoint(k[size_t(a)].eye, k[size_t(a) + 1].eye), what + " eye");
    expect_vec_eq(c.look_at, midpoint(k[size_t(a)].look_at, k[size_t(a) + 1].look_at), what + " look_at");
    expect_vec_eq(c.up, midpoint(k[size_t(a)].up, k[size_t(a) + 1].up), what + " up");
  }
  // 4 frames over 2 keys: frame 1 lies a third of the way.
  SceneDesc two = desc;
  two.camera_path.resize(2);
  const CameraDesc c = camera_for_frame(two, 1, 4, false);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(c.eye[i], k[0].eye[i] + (k[1].eye[i] - k[0].eye[i]) / 3, 4e-6f) << "component " << i;
}

TEST(Keyframes, FewKeysOrFrames) {
  SceneDesc desc = keyed_scene();
  // One frame: the first key.
  expect_vec_eq(camera_for_frame(desc, 0, 1, false).eye, desc.camera_path[0].eye, "one frame");
  // One key: that key for every frame.
  desc.camera_path.resize(1);
  for (int f = 0; f < 5; ++f) expect_vec_eq(camera_for_frame(desc, f, 5, false).eye, desc.camera_path[0].eye, "one key");
  // No keys, no orbit: the scene camera.
  desc.camera_path.clear();
  for (int f = 0; f < 5; ++f) {
    const CameraDesc c = camera_for_frame(desc, f, 5, false);
    expect_vec_eq(c.eye, desc.camera.eye, "no keys");
    expect_same_view_settings(c, desc.camera);
  }
}

TEST(FramePath, NumbersFromOneBeforeTheExtension) {
  EXPECT_EQ(frame_path("out.png", 0, 1), std::filesystem::path("out.png"));
  EXPECT_EQ(frame_path("dir/out.exr", 0, 1), std::filesystem::path("dir/out.exr"));
  EXPECT_EQ(frame_path("out.png", 0, 12), std::filesystem::path("out_0001.png"));
  EXPECT_EQ(frame_path("out.png", 2, 12), std::filesystem::path("out_0003.png"));
  EXPECT_EQ(frame_path("out.png", 11, 12), std::filesystem::path("out_0012.png"));
  EXPECT_EQ(frame_path("a/b/out.exr", 0, 2), std::filesystem::path("a/b/out_0001.exr"));
  EXPECT_EQ(frame_path("/tmp/x/render.hdr", 41, 100), std::filesystem::path("/tmp/x/render_0042.hdr"));
  EXPECT_EQ(frame_path("shot.v2.png", 0, 3), std::filesystem::path("shot.v2_0001.png"));  // only the last extension
  EXPECT_EQ(frame_path("out.png", 9999, 100000), std::filesystem::path("out_10000.png"));  // widens past 4 digits
  // Distinct frames never share a name.
  std::set<std::string> names;
  for (int f = 0; f < 250; ++f) names.insert(frame_path("o.png", f, 250).string());
  EXPECT_EQ(names.size(), 250u);
}

}  // namespace
}  // namespace icr
