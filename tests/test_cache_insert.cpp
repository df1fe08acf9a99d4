/*
 * test_cache_insert.cpp: clamp_record_radius and cache_insert (tasks/cache_insert.h) in a
 * PassContext over the Cornell box and its camera (eye z = -800 looking along +z, vertical
 * field of view 39.3 degrees, 400 rows), with a = 1/4 and spacing limits of 1.5 and 20 pixels.
 * A pixel's footprint at depth d is 2 d tan(fov / 2) / height (camera.h), computed here in
 * double precision from the camera's parameters and checked against the spacing of the
 * camera's own rays. Then, for records built by hand:
 *  - the gradient clamp: R <= E / |grad_t E| in luminance (per-channel gradients weighed by
 *    the luminance coefficients), leaving the gradient untouched when it decides;
 *  - the image clamp: the influence radius a R between min and max spacing times the footprint
 *    at the record's depth (a depth along the view axis: off-axis records at the same depth
 *    share it), returned by clamp_record_radius;
 *  - where the minimum spacing wins over the gradient limit, the translational gradient is
 *    scaled so that |grad| R = E exactly, its direction and the rotational gradient kept;
 *  - cache_insert stores the clamped record, without gradients when they are switched off.
 */
#include <gtest/gtest.h>

#include <cmath>

#include "accel/accel.h"
#include "light/lights.h"
#include "render_support.h"
#include "support.h"
#include "tasks/cache_insert.h"

namespace icr {
namespace {

constexpr float kA = 0.25f, kMinPx = 1.5f, kMaxPx = 20.0f;

class ClampRadius : public ::testing::Test {
 protected:
  void SetUp() override {
    desc_ = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
    desc_.render.accuracy = kA;
    desc_.render.min_spacing_px = kMinPx;
    desc_.render.max_spacing_px = kMaxPx;
    scene_ = std::make_unique<Scene>(load_scene(desc_));
    accel_ = std::make_unique<Accel>(*scene_);
    lights_ = std::make_unique<Lights>(*scene_, *accel_, desc_.sun, desc_.sky);
    camera_ = std::make_unique<Camera>(desc_.camera);
    pass_ = std::make_unique<PassContext>(
        PassContext{ShadingContext{*scene_, *accel_, *lights_, *camera_, desc_.render}, nullptr, nullptr});
  }

  // One pixel's world size at the depth of p, from first principles (the camera looks along +z).
  double footprint(Vec3 p) const {
    const double depth = double(p.z) - double(desc_.camera.eye.z);
    return 2 * depth * std::tan(double(desc_.camera.vfov_deg) * 3.14159265358979323846 / 360) / desc_.camera.height;
  }

  // A grey record (luminance = each channel, as the coefficients sum to 1) on the floor.
  static Record grey_record(Vec3 p, float e, float radius, Vec3 grad = Vec3(0)) {
    Record r;
    r.position = p;
    r.normal = {0, 1, 0};
    r.irradiance = Vec3(e);
    r.radius = radius;
    for (int c = 0; c < 3; ++c) {
      r.trans_grad[c] = grad;
      r.rot_grad[c] = Vec3(0.1f * float(c + 1), -0.2f, 0.3f);
    }
    return r;
  }

  SceneDesc desc_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Lights> lights_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<PassContext> pass_;
};

const Vec3 kFloor(278, 0, 200);  // depth 1000: one pixel is 1.7858 units; R from 10.71 to 142.9

TEST_F(ClampRadius, FootprintIsTheSpacingOfAdjacentPixelRays) {
  for (Vec3 p : {kFloor, Vec3(278, 273, 0), Vec3(50, 500, 550), Vec3(278, 273, -700)}) {
    EXPECT_NEAR(camera_->pixel_footprint(p), footprint(p), 1e-5 * footprint(p));
    // The rays through the centres of two vertically adjacent pixels at the image centre,
    // followed to the plane z = p.z, are one footprint apart.
    const float depth = p.z - camera_->eye().z;
    const Vec3 d0 = camera_->direction(300, 200), d1 = camera_->direction(300, 201);
    const Vec3 q0 = d0 * (depth / d0.z), q1 = d1 * (depth / d1.z);  // relative to the eye
    EXPECT_NEAR(length(q1 - q0), footprint(p), 1e-4 * footprint(p));
  }
}

TEST_F(ClampRadius, RadiusBetweenTheLimitsIsKept) {
  Record r = grey_record(kFloor, 1.0f, 50.0f);
  const float influence = clamp_record_radius(*pass_, r);
  EXPECT_FLOAT_EQ(r.radius, 50.0f);
  EXPECT_FLOAT_EQ(influence, kA * 50.0f);
}

TEST_F(ClampRadius, MaximumSpacing) {
  const double limit = kMaxPx * footprint(kFloor);  // influence radius: 35.7
  Record r = grey_record(kFloor, 1.0f, 1000.0f);
  const float influence = clamp_record_radius(*pass_, r);
  EXPECT_NEAR(influence, limit, 1e-5 * limit);
  EXPECT_NEAR(r.radius, limit / kA, 1e-5 * limit / kA);
}

TEST_F(ClampRadius, MinimumSpacing) {
  const double limit = kMinPx * footprint(kFloor);  // influence radius: 2.68
  Record r = grey_record(kFloor, 1.0f, 1.0f);
  const float influence = clamp_record_radius(*pass_, r);
  EXPECT_NEAR(influence, limit, 1e-5 * limit);
  EXPECT_NEAR(r.radius, limit / kA, 1e-5 * limit / kA);
}

TEST_F(ClampRadius, LimitsScaleWithDepthAlongTheViewAxis) {
  for (float z : {-400.0f, 0.0f, 300.0f, 550.0f})
    for (Vec3 offset : {Vec3(0), Vec3(-250, 0, 0), Vec3(200, 270, 0)}) {  // off-axis, same depth
      const Vec3 p = Vec3(278, 0, z) + offset;
      Record lo = grey_record(p, 1.0f, 1e-3f), hi = grey_record(p, 1.0f, 1e6f);
      EXPECT_NEAR(clamp_record_radius(*pass_, lo), kMinPx * footprint(p), 1e-5 * kMinPx * footprint(p)) << z;
      EXPECT_NEAR(clamp_record_radius(*pass_, hi), kMaxPx * footprint(p), 1e-5 * kMaxPx * footprint(p)) << z;
    }
}

TEST_F(ClampRadius, GradientLimitsTheRadius) {
  // E = 2, |grad| = 0.04: R <= 50, inside the spacing limits [10.7, 142.9].
  const Vec3 grad(0.024f, 0.0f, -0.032f);  // length 0.04
  Record r = grey_record(kFloor, 2.0f, 120.0f, grad);
  const float influence = clamp_record_radius(*pass_, r);
  EXPECT_NEAR(r.radius, 50.0f, 50.0f * 1e-5f);
  EXPECT_NEAR(influence, kA * 50.0f, kA * 50.0f * 1e-5f);
  for (int c = 0; c < 3; ++c) {  // the gradient decided: it stays (to rounding of R * |grad| = E)
    EXPECT_NEAR(r.trans_grad[c].x, grad.x, 1e-6f * 0.04f);
    EXPECT_NEAR(r.trans_grad[c].z, grad.z, 1e-6f * 0.04f);
  }
  // A gentler gradient than the radius needs leaves both alone.
  Record gentle = grey_record(kFloor, 2.0f, 40.0f, grad);
  clamp_record_radius(*pass_, gentle);
  EXPECT_FLOAT_EQ(gentle.radius, 40.0f);
  EXPECT_EQ(gentle.trans_grad[1].x, grad.x);
  EXPECT_EQ(gentle.trans_grad[1].z, grad.z);
}

TEST_F(ClampRadius, GradientIsMeasuredInLuminance) {
  // A gradient in the red channel only counts with red's luminance weight 0.2126: with
  // E = (1, 2, 3) (luminance 0.2126 + 1.4304 + 0.2166 = 1.8596) and d(red)/dx = 0.1,
  // R <= 1.8596 / 0.02126 = 87.47.
  Record r = grey_record(kFloor, 0.0f, 140.0f);
  r.irradiance = {1, 2, 3};
  for (int c = 0; c < 3; ++c) r.trans_grad[c] = Vec3(0);
  r.trans_grad[0] = {0.1f, 0, 0};
  clamp_record_radius(*pass_, r);
  const double e = 0.2126 * 1 + 0.7152 * 2 + 0.0722 * 3;
  EXPECT_NEAR(r.radius, e / (0.2126 * 0.1), 1e-4 * e / (0.2126 * 0.1));
  // The same gradient in green is 0.7152 / 0.2126 times steeper in luminance.
  Record g = r;
  g.radius = 140.0f;
  g.trans_grad[0] = Vec3(0);
  g.trans_grad[1] = {0.1f, 0, 0};
  clamp_record_radius(*pass_, g);
  EXPECT_NEAR(g.radius, e / (0.7152 * 0.1), 1e-4 * e / (0.7152 * 0.1));
}

TEST_F(ClampRadius, MinimumSpacingWinsAndTheGradientIsRescaled) {
  // E = 1, |grad| = 0.2: the gradient allows R = 5, below the minimum R = 10.71. The radius
  // becomes the minimum and the gradient shrinks by 5 / 10.71 so that |grad| R = E.
  const Vec3 grad(0, 0.12f, 0.16f);  // length 0.2
  Record r = grey_record(kFloor, 1.0f, 30.0f, grad);
  const Record before = r;
  const double min_radius = kMinPx * footprint(kFloor) / kA;
  clamp_record_radius(*pass_, r);
  EXPECT_NEAR(r.radius, min_radius, 1e-5 * min_radius);
  const double scale = 1.0 / (0.2 * min_radius);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r.trans_grad[c].x, 0.0f, 1e-9f);
    EXPECT_NEAR(r.trans_grad[c].y, 0.12 * scale, 1e-5 * 0.12 * scale) << c;
    EXPECT_NEAR(r.trans_grad[c].z, 0.16 * scale, 1e-5 * 0.16 * scale) << c;
    EXPECT_NEAR(length(r.trans_grad[c]) * r.radius, 1.0f, 1e-5f) << c;  // |grad| R = E
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.rot_grad[c][k], before.rot_grad[c][k]);  // untouched
  }
  EXPECT_EQ(r.irradiance.x, 1.0f);
  EXPECT_EQ(r.position.z, kFloor.z);
}

TEST_F(ClampRadius, ExtrapolationNeverMoreThanDoublesE) {
  // Whatever wins, afterwards |grad_t E| (luminance) * R <= E (to rounding).
  for (float e : {0.01f, 0.5f, 3.0f})
    for (float g : {0.0f, 1e-4f, 0.01f, 0.3f, 10.0f})
      for (float radius : {0.5f, 20.0f, 100.0f, 1e4f}) {
        Record r = grey_record(kFloor, e, radius, Vec3(g * 0.6f, 0, g * 0.8f));
        clamp_record_radius(*pass_, r);
        EXPECT_LE(length(r.trans_grad[0]) * r.radius, e * (1 + 1e-5f)) << e << " " << g << " " << radius;
        EXPECT_GE(r.radius * kA, kMinPx * footprint(kFloor) * (1 - 1e-5));
        EXPECT_LE(r.radius * kA, kMaxPx * footprint(kFloor) * (1 + 1e-5));
      }
  // With no irradiance at all, no gradient can hold: it is dropped.
  Record dark = grey_record(kFloor, 0.0f, 50.0f, Vec3(0.1f, 0, 0));
  clamp_record_radius(*pass_, dark);
  EXPECT_FLOAT_EQ(dark.radius, 50.0f);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(length(dark.trans_grad[c]), 0.0f);
}

TEST_F(ClampRadius, CacheInsertStoresTheClampedRecord) {
  for (bool gradients : {true, false}) {
    desc_.render.gradients = gradients;
    CacheConfig config;
    config.lo = scene_->bounds.lo - Vec3(10);
    config.hi = scene_->bounds.hi + Vec3(10);
    config.accuracy = kA;
    config.max_bytes = size_t(64) << 20;
    auto cache = make_cache(CacheVariant::tra, config);
    PassContext pass = *pass_;
    pass.cache = cache.get();
    Record r = grey_record(kFloor, 1.0f, 30.0f, Vec3(0, 0.12f, 0.16f));
    Record expected = r;
    clamp_record_radius(pass, expected);
    cache_insert(pass, r);
    cache->end_frame();
    ASSERT_EQ(cache->stats().records, 1u);
    Record stored;
    cache->global().for_each_record([&](uint32_t id) { stored = cache->global().record(id); });
    EXPECT_EQ(stored.radius, expected.radius);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(stored.trans_grad[c][k], gradients ? expected.trans_grad[c][k] : 0.0f) << gradients;
        EXPECT_EQ(stored.rot_grad[c][k], gradients ? expected.rot_grad[c][k] : 0.0f) << gradients;
      }
    // The record is found where it stands.
    Vec3 e;
    EXPECT_TRUE(cache->lookup(kFloor, Vec3(0, 1, 0), 0, e));
    EXPECT_FLOAT_EQ(e.x, 1.0f);
  }
}

}  // namespace
}  // namespace icr
