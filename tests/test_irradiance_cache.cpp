/*
 * test_irradiance_cache.cpp: the irradiance cache (TRA, one thread unless stated) held to
 * path-traced references and to its own sample counts.
 *
 * Image tolerances: RMSE over pixels clamped to 1, the measure of the pbrt-v2 comparison in
 * the README. pbrt-v2's irradiance cache scores 0.011 on the benchmark Cornell box; ours must
 * do at least as well at default settings (it measures ~0.008: most of it is the 9-sample
 * pixel noise along edges, the reference's own noise is ~0.001). A cache that lost its
 * indirect light would still score ~0.012, so the mean radiance is held within 1% as well
 * (indirect light is 13% of it).
 */
#include <gtest/gtest.h>

#include "gi/record_compute.h"
#include "film/image_io.h"
#include "render_support.h"
#include "support.h"
#include "tasks/pass_context.h"

namespace icr {
namespace {

const std::filesystem::path kCornell = test::source_dir() / "scenes" / "cornell.json";

void expect_matches_reference(const Film& film, const std::filesystem::path& reference, double max_rmse) {
  const Film ref = read_image(reference);
  const double error = rmse(film, ref);
  EXPECT_LT(error, max_rmse) << "against " << reference;
  const Vec3 mean = film.mean(), ref_mean = ref.mean();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], ref_mean[c], 0.01 * ref_mean[c]) << "channel " << c;
  std::printf("RMSE %.5f against %s; mean %.5f vs %.5f\n", error, reference.filename().c_str(), mean.y, ref_mean.y);
}

// Single pixels far brighter than the reference away from the light (where antialiasing of a
// radiance-17 emitter legitimately differs): the mark of an unbounded gradient extrapolation.
int fireflies(const Film& film, const Film& ref) {
  int count = 0;
  for (int y = 1; y + 1 < ref.height; ++y)
    for (int x = 1; x + 1 < ref.width; ++x) {
      bool near_light = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) near_light = near_light || max_component(ref.at(x + dx, y + dy)) > 0.5f;
      if (!near_light && max_component(film.at(x, y) - ref.at(x, y)) > 0.25f) ++count;
    }
  return count;
}

TEST(IrradianceCacheImage, CornellAtDefaultsMatchesPathReference) {
  const auto reference = test::source_dir() / "data" / "references" / "cornell-path.exr";
  for (uint32_t seed : {0u, 1u}) {
    SceneDesc desc = test::load_desc(kCornell);
    desc.render.seed = seed;
    const auto out = test::render_desc(desc, CacheVariant::wf, 2);
    expect_matches_reference(out.film, reference, 0.011);
    EXPECT_EQ(fireflies(out.film, read_image(reference)), 0) << "seed " << seed;
  }
}

TEST(IrradianceCacheImage, McGuireCornellBoxMatchesPathReference) {
  if (test::shared_scenes().empty()) GTEST_SKIP() << "../shared/scenes is absent: CornellBox-Original unavailable";
  const auto out = test::render_desc(test::load_desc(test::source_dir() / "tests" / "data" / "cornell-original-small.json"),
                                     CacheVariant::wf, 2);
  // 200x150: pixels are 3x larger than at 600x400, so edge noise weighs more; measured 0.018.
  expect_matches_reference(out.film, test::source_dir() / "data" / "references" / "cornell-original-small-path.exr",
                           0.025);
}

// Mirrors, glass and glossy lobes (camera_path.h): the cache behind specular chains against the
// path tracer's same transport. Tolerances: measured RMSE plus a margin (stated at each test);
// the means within 1%, and no fireflies.
TEST(IrradianceCacheImage, GlossyCornellMatchesPathReference) {
  const auto reference = test::source_dir() / "data" / "references" / "cornell-glossy-small-path.exr";
  const auto out = test::render_desc(test::load_desc(test::source_dir() / "tests" / "data" / "cornell-glossy-small.json"),
                                     CacheVariant::wf, 2);
  // 150x100 at 9 spp: measured 0.0033 (glossy highlights sampled through the lobe add pixel
  // noise to the cache's interpolation error); the mean within 1% holds the mirror block's share.
  expect_matches_reference(out.film, reference, 0.005);
  EXPECT_EQ(fireflies(out.film, read_image(reference)), 0);
}

TEST(IrradianceCacheImage, McGuireSphereBoxMatchesPathReference) {
  if (test::shared_scenes().empty()) GTEST_SKIP() << "../shared/scenes is absent: CornellBox-Sphere unavailable";
  const auto reference = test::source_dir() / "data" / "references" / "cornell-sphere-small-path.exr";
  const auto out = test::render_desc(test::load_desc(test::source_dir() / "tests" / "data" / "cornell-sphere-small.json"),
                                     CacheVariant::wf, 2);
  // 200x150: measured 0.0116, most of it edge noise as in the original box (0.018 there).
  expect_matches_reference(out.film, reference, 0.016);
  EXPECT_EQ(fireflies(out.film, read_image(reference)), 0);
}

// Interpolation error of one cache against accurate irradiance at the camera's hit points.
double interpolation_error(bool gradients, uint64_t& records) {
  SceneDesc desc = test::load_desc(kCornell);
  desc.camera.width = 120;
  desc.camera.height = 80;
  desc.render.spp = 1;
  desc.render.accuracy = 0.4f;  // few records, far apart: where interpolation matters
  desc.render.gradients = gradients;
  const Scene scene = load_scene(desc);
  RenderOptions options;
  options.cache = CacheVariant::tra;
  Renderer renderer(scene, desc, options);
  RenderStats stats;
  renderer.render_frame(stats);
  records = stats.cache.records;
  const ShadingContext ctx{scene, renderer.accel(), renderer.lights(), renderer.camera(), desc.render};
  double squares = 0;
  int n = 0;
  for (int y = 3; y < 80; y += 7)
    for (int x = 3; x < 120; x += 7) {
      const Vec3 dir = renderer.camera().direction(float(x) + 0.5f, float(y) + 0.5f);
      Hit hit;
      RayCounts counts;
      if (!renderer.accel().intersect(renderer.camera().eye(), dir, 1e30f, hit, RayKind::primary, counts)) continue;
      const SurfacePoint sp = make_surface(scene, hit, dir);
      Vec3 cached;
      if (!renderer.cache()->lookup(sp.p, sp.ns, 0, cached)) continue;
      HemisphereSamples s = make_hemisphere_samples(8192);
      gather_hemisphere_rows(ctx, sp, 0, 77, 0, s.layout.theta, nullptr, s, counts);
      const Vec3 exact = record_from_samples(s, Frame(sp.ns), sp.p).irradiance;
      squares += double(luminance(cached - exact) * luminance(cached - exact));
      ++n;
    }
  return std::sqrt(squares / std::max(1, n));
}

TEST(IrradianceCacheGradients, LowerTheErrorAtTheSameRecordCount) {
  uint64_t records_with = 0, records_without = 0;
  const double with_gradients = interpolation_error(true, records_with);
  const double without_gradients = interpolation_error(false, records_without);
  EXPECT_EQ(records_with, records_without);
  EXPECT_LT(with_gradients, 0.9 * without_gradients);
  std::printf("interpolation RMS error: %.5f with gradients, %.5f without (%llu records)\n", with_gradients,
              without_gradients, static_cast<unsigned long long>(records_with));
}

// Ward's counts are the paper's rule alone: no neighbour clamping (which takes this count from
// 2,541 to about 3,750) and his image clamp's 1.5 pixels, the default when the band was set.
uint64_t records_at_accuracy(float accuracy, ErrorMetric metric = ErrorMetric::ward) {
  SceneDesc desc = test::load_desc(kCornell);
  desc.render.accuracy = accuracy;
  desc.render.error_metric = metric;
  if (metric == ErrorMetric::ward) {
    desc.render.neighbour_clamp = false;
    desc.render.min_spacing_px = 1.5f;
  }
  desc.render.spp = 1;
  return test::render_desc(desc, CacheVariant::tra, 1).stats.cache.records;
}

TEST(IrradianceCacheCounts, CornellRecordsInBandAndFallingWithAccuracy) {
  // Band: Ward's count at his default accuracy, measured at 1 spp (records depend on hit points,
  // not on the sample count), about +-13% around the 2,541 measured when this was written.
  const uint64_t at_default = records_at_accuracy(0.25f);
  EXPECT_GT(at_default, 2200u);
  EXPECT_LT(at_default, 2900u);
  std::printf("records at the default accuracy: %llu\n", static_cast<unsigned long long>(at_default));
  uint64_t previous = UINT64_MAX;
  for (float a : {0.1f, 0.25f, 0.5f, 0.8f}) {
    const uint64_t records = a == 0.25f ? at_default : records_at_accuracy(a);
    std::printf("accuracy %.2f: %llu records\n", a, static_cast<unsigned long long>(records));
    EXPECT_LT(records, previous) << "records did not fall when accuracy grew to " << a;
    previous = records;
  }
}

TEST(IrradianceCacheCounts, CornellHessianRecordsFallWithAccuracy) {
  uint64_t previous = UINT64_MAX;
  for (float a : {0.2f, 0.4f, 0.8f}) {
    const uint64_t records = records_at_accuracy(a, ErrorMetric::hessian);
    std::printf("hessian, accuracy %.2f: %llu records\n", a, static_cast<unsigned long long>(records));
    EXPECT_LT(records, previous) << "records did not fall when accuracy grew to " << a;
    previous = records;
  }
}

// Exactly none without neighbour clamping. With it (the default) a record made late in the first
// render may shrink an earlier one and leave points it covered uncovered: a few, at most 4% of
// the first render's records (28 of 1,179 when this was written).
RenderStats second_render(bool neighbour_clamp, RenderStats& first) {
  SceneDesc desc = test::load_desc(kCornell);
  desc.render.neighbour_clamp = neighbour_clamp;
  desc.camera.width = 300;
  desc.camera.height = 200;
  // The same camera samples both times: adaptive sampling would let the second render's pixels,
  // interpolating a fuller cache, take samples the first never took.
  desc.render.noise_threshold = 0;
  desc.render.spp = 4;  // each pixel's samples lie where the first render's did: 4 show it
  const Scene scene = load_scene(desc);
  RenderOptions options;
  options.cache = CacheVariant::tra;
  Renderer renderer(scene, desc, options);
  RenderStats second;
  renderer.render_frame(first);
  renderer.render_frame(second);
  return second;
}

TEST(IrradianceCacheCounts, SecondRenderOverAFullCacheCreatesNoRecord) {
  RenderStats first;
  const RenderStats second = second_render(false, first);
  EXPECT_GT(first.totals.records_created, 0u);
  EXPECT_EQ(second.totals.records_created, 0u);
  EXPECT_EQ(second.totals.interpolated, second.totals.lookups);
  RenderStats first_clamped;
  const RenderStats second_clamped = second_render(true, first_clamped);
  std::printf("neighbour clamping: %llu records, then %llu more\n",
              static_cast<unsigned long long>(first_clamped.totals.records_created),
              static_cast<unsigned long long>(second_clamped.totals.records_created));
  EXPECT_LE(second_clamped.totals.records_created, first_clamped.totals.records_created / 25);
}

}  // namespace
}  // namespace icr
