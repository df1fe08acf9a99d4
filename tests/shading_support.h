/*
 * shading_support.h: a scene loaded with everything a hemisphere gather needs (Embree scene,
 * lights, camera), for tests that compute records at chosen points: test_gradients,
 * test_hessian, test_record_refine.
 */
#pragma once
#include <memory>

#include "accel/accel.h"
#include "gi/record_compute.h"
#include "light/lights.h"
#include "render_support.h"

namespace icr::test {

class ShadingScene {
 public:
  explicit ShadingScene(const std::filesystem::path& file)
      : desc_(load_desc(file)),
        scene_(std::make_unique<Scene>(load_scene(desc_))),
        accel_(std::make_unique<Accel>(*scene_)),
        lights_(std::make_unique<Lights>(*scene_, *accel_, desc_.sun, desc_.sky)),
        camera_(std::make_unique<Camera>(desc_.camera)) {}

  // The hemisphere samples of `rays` rays at p with normal n, one bounce, random streams keyed
  // by `seed` (the same seed at nearby points: differences are not noise).
  // `refine`: then refine_bright_strata, its added rays counted in *added.
  HemisphereSamples gather(Vec3 p, Vec3 n, int rays, uint32_t seed = 1234, bool refine = false, int* added = nullptr) const {
    const ShadingContext ctx{*scene_, *accel_, *lights_, *camera_, desc_.render};
    SurfacePoint sp;
    sp.p = p;
    sp.ng = sp.ns = n;
    HemisphereSamples s = make_hemisphere_samples(rays);
    RayCounts counts;
    gather_hemisphere_rows(ctx, sp, 0, seed, 0, s.layout.theta, nullptr, s, counts);
    if (refine) {
      const int more = refine_bright_strata(ctx, sp, 0, seed, nullptr, s, counts);
      if (added) *added += more;
    }
    return s;
  }
  Record record_at(Vec3 p, Vec3 n, int rays, uint32_t seed = 1234) const {
    return record_from_samples(gather(p, n, rays, seed), Frame(n), p);
  }

 private:
  SceneDesc desc_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Lights> lights_;
  std::unique_ptr<Camera> camera_;
};

}  // namespace icr::test
