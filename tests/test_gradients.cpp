/*
 * test_gradients.cpp: the irradiance gradients of a record against finite differences.
 * On the Cornell box floor, records are computed with many rays at a point and at points
 * moved a little (same random streams, so the difference is not noise), and with the normal
 * tilted; the gradient's first-order prediction must match the measured change.
 */
#include <gtest/gtest.h>

#include "accel/accel.h"
#include "gi/record_compute.h"
#include "light/lights.h"
#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

class Gradients : public ::testing::Test {
 protected:
  void SetUp() override {
    desc_ = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
    scene_ = std::make_unique<Scene>(load_scene(desc_));
    accel_ = std::make_unique<Accel>(*scene_);
    lights_ = std::make_unique<Lights>(*scene_, *accel_, desc_.sun, desc_.sky);
    camera_ = std::make_unique<Camera>(desc_.camera);
  }
  Record record_at(Vec3 p, Vec3 n) const {
    const ShadingContext ctx{*scene_, *accel_, *lights_, *camera_, desc_.render};
    SurfacePoint sp;
    sp.p = p;
    sp.ng = sp.ns = n;
    HemisphereSamples s = make_hemisphere_samples(65536);
    RayCounts counts;
    gather_hemisphere_rows(ctx, sp, 0, 1234, 0, s.layout.theta, nullptr, s, counts);
    return record_from_samples(s, Frame(n), p);
  }
  SceneDesc desc_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Lights> lights_;
  std::unique_ptr<Camera> camera_;
};

TEST_F(Gradients, TranslationalMatchesFiniteDifferences) {
  const Vec3 p(420, 0.01f, 120), n(0, 1, 0);
  const Record r = record_at(p, n);
  for (Vec3 step : {Vec3(15, 0, 0), Vec3(0, 0, 15), Vec3(-15, 0, 0)}) {
    const Record moved = record_at(p + step, n);
    for (int c = 0; c < 3; ++c) {
      const float measured = moved.irradiance[c] - r.irradiance[c];
      const float predicted = dot(step, r.trans_grad[c]);
      EXPECT_NEAR(predicted, measured, 0.25f * std::fabs(measured) + 0.002f * r.irradiance[c])
          << "channel " << c << " step (" << step.x << ", " << step.z << ")";
    }
  }
}

TEST_F(Gradients, RotationalMatchesFiniteDifferences) {
  const Vec3 p(420, 60, 120), n(0, 1, 0);  // in the air: a tilted hemisphere must not dip below the floor
  const Record r = record_at(p, n);
  for (Vec3 tilted : {normalize(Vec3(0.08f, 1, 0)), normalize(Vec3(0, 1, -0.08f))}) {
    const Record turned = record_at(p, tilted);
    for (int c = 0; c < 3; ++c) {
      const float measured = turned.irradiance[c] - r.irradiance[c];
      const float predicted = dot(cross(n, tilted), r.rot_grad[c]);
      EXPECT_NEAR(predicted, measured, 0.25f * std::fabs(measured) + 0.002f * r.irradiance[c]) << "channel " << c;
    }
  }
}

}  // namespace
}  // namespace icr
