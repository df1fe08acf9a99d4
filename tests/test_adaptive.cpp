/*
 * test_adaptive.cpp: adaptive pixel sampling (--noise-threshold): the pixel estimate's
 * standard error and stopping rule, the progressive sample sequences (nets at every power of 2,
 * uniform per pixel), and renders in which a flat region stops early, edges take more samples
 * and the image mean stays within 0.5% of the fixed-spp image, dark flat regions take more
 * samples than bright ones (the error is judged on screen, in sRGB) and their sRGB error falls
 * below that of the same samples spread evenly (fewer, in fact: the mean rounded down), and in
 * which --seed changes the samples.
 */
#include <cmath>

#include <gtest/gtest.h>

#include "core/color.h"
#include "core/sampling.h"
#include "film/pixel_estimate.h"
#include "render_support.h"
#include "support.h"

namespace icr::test {
namespace {

TEST(PixelEstimate, ConstantSamplesConvergeAtOnceAndKeepTheirMean) {
  PixelEstimate e;
  e.add(Vec3(0.3f));
  EXPECT_FALSE(e.converged(0.01));  // one sample says nothing about noise
  e.add(Vec3(0.3f));
  EXPECT_TRUE(e.converged(0.01));
  EXPECT_FLOAT_EQ(e.mean().y, 0.3f);
}

TEST(PixelEstimate, StandardErrorIsSigmaOverRootN) {
  // Luminance 0 and 1 alternately: sample variance n/(4(n-1)), so SE = sqrt(1/(4(n-1))).
  PixelEstimate e;
  for (int i = 0; i < 64; ++i) e.add(Vec3(float(i % 2)));
  EXPECT_NEAR(e.standard_error(), std::sqrt(1.0 / (4.0 * 63.0)), 1e-9);
  EXPECT_FALSE(e.converged(0.05));  // SE 0.063 against 0.05 * 0.5
  EXPECT_TRUE(e.converged(0.13));
}

TEST(PixelEstimate, DarkPixelsAreJudgedOnScreenAndAgainstTheFloor) {
  // Mean 0.001, SE 2.6e-4 in linear terms: below the floor of the linear rule this replaced
  // (0.01 * 0.05), but 3.3e-3 on screen (the sRGB slope there is 12.92) against 0.1 * T.
  PixelEstimate e;
  for (int i = 0; i < 16; ++i) e.add(Vec3(i % 2 ? 0.002f : 0.0f));
  EXPECT_NEAR(e.display_error(), 12.92 * e.standard_error(), 1e-12);
  EXPECT_FALSE(e.converged(0.03));
  EXPECT_TRUE(e.converged(0.04));
}

TEST(PixelEstimate, ADarkPixelNeedsALowerRelativeErrorThanABrightOne) {
  // The same relative standard error (about 3%) at means 0.02 and 0.5: relative to the displayed
  // value the dark pixel's is larger (the sRGB curve's slope over its value grows towards black),
  // so a threshold between the two stops the bright pixel alone.
  PixelEstimate dark, bright;
  for (int i = 0; i < 64; ++i) {
    dark.add(Vec3(i % 2 ? 0.025f : 0.015f));
    bright.add(Vec3(i % 2 ? 0.625f : 0.375f));
  }
  const double rel_dark = dark.display_error() / double(linear_to_srgb(0.02f));
  const double rel_bright = bright.display_error() / double(linear_to_srgb(0.5f));
  EXPECT_GT(rel_dark, 1.2 * rel_bright);  // the sRGB curve's slope over value grows towards black
  const double between = 0.5 * (rel_dark + rel_bright);
  EXPECT_TRUE(bright.converged(between));
  EXPECT_FALSE(dark.converged(between));
}

// A pixel stopped by `converged` on adaptive sampling's schedule for 64 spp, its samples uniform
// in [0, 2 mean] (a relative standard deviation of 58%): (samples taken, its mean).
template <class Rule>
std::pair<int, double> sampled_pixel(Rule converged, double mean, Rng& rng) {
  PixelEstimate e;
  while (e.count() < 64) {
    const int round = e.count() == 0 ? adaptive_min_samples(64) : adaptive_batch(64);
    for (int i = 0; i < round; ++i) e.add(Vec3(float(2 * mean * double(rng.uniform()))));
    if (converged(e)) break;
  }
  return {e.count(), double(e.mean().y)};
}

TEST(PixelEstimate, ADarkFlatRegionTakesMoreSamplesThanUnderTheLinearRuleAndItsScreenErrorFalls) {
  // 4096 pixels of a flat region at linear 0.01 (on screen 0.10), stopped by the display rule at
  // the default threshold and by the rule it replaced (SE <= 0.2 max(mean, 0.05), linear, the
  // old default): at least 1.5 times the samples, and a lower RMSE of the displayed means.
  const double truth = 0.01;
  const auto linear_rule = [](const PixelEstimate& e) {
    return e.count() > 1 && e.standard_error() <= 0.2 * std::max(double(e.mean().y), 0.05);
  };
  const auto display_rule = [](const PixelEstimate& e) { return e.converged(RenderSettings{}.noise_threshold); };
  Rng rng_a(5), rng_b(5);
  double samples_linear = 0, samples_display = 0, error_linear = 0, error_display = 0;
  const double shown = linear_to_srgb(float(truth));
  for (int k = 0; k < 4096; ++k) {
    const auto [n_a, m_a] = sampled_pixel(linear_rule, truth, rng_a);
    const auto [n_b, m_b] = sampled_pixel(display_rule, truth, rng_b);
    samples_linear += n_a;
    samples_display += n_b;
    error_linear += std::pow(linear_to_srgb(float(m_a)) - shown, 2);
    error_display += std::pow(linear_to_srgb(float(m_b)) - shown, 2);
  }
  EXPECT_GT(samples_display, 1.5 * samples_linear);
  EXPECT_LT(std::sqrt(error_display), 0.85 * std::sqrt(error_linear));  // 1 / sqrt(1.5) would be 0.82
}

TEST(ProgressiveSequence, EveryPrefixCoversTheSquareEvenly) {
  // The first 16 points of any pixel's sequence fall in at least 12 of the 4x4 cells (random
  // points would average 10.3), and the first 64 in at least 48 of the 8x8 cells (random: 40.7).
  for (uint32_t scramble : {0u, 7u, 123456u}) {
    for (int side : {4, 8}) {
      std::vector<int> cells(size_t(side * side), 0);
      for (int i = 0; i < side * side; ++i) {
        float u, v;
        progressive_2d(uint32_t(i), scramble, u, v);
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        ASSERT_GE(v, 0.0f);
        ASSERT_LT(v, 1.0f);
        ++cells[size_t(int(v * float(side)) * side + int(u * float(side)))];
      }
      int covered = 0;
      for (int c : cells) covered += c > 0;
      EXPECT_GE(covered, side * side * 3 / 4) << "scramble " << scramble << ", " << side << "x" << side;
    }
  }
}

TEST(ProgressiveSequence, EveryPowerOfTwoPrefixIsANet) {
  // The first 2^k points have one point in each cell of every 2^a x 2^(k-a) grid; the first 2^k
  // of the 1D sequence (the light choice) one in each of 2^k strata.
  for (uint32_t scramble : {0u, 7u, 123456u}) {
    for (int k = 0; k <= 8; ++k) {
      const int n = 1 << k;
      for (int a = 0; a <= k; ++a) {
        const int columns = 1 << a, rows = n / columns;
        std::vector<int> cells(size_t(n), 0);
        for (int i = 0; i < n; ++i) {
          float u, v;
          progressive_2d(uint32_t(i), scramble, u, v);
          ++cells[size_t(int(v * float(rows)) * columns + int(u * float(columns)))];
        }
        for (int c : cells) ASSERT_EQ(c, 1) << "scramble " << scramble << ", " << columns << "x" << rows;
      }
      std::vector<int> strata(size_t(n), 0);
      for (int i = 0; i < n; ++i) {
        const float x = progressive_1d(uint32_t(i), scramble);
        ASSERT_GE(x, 0.0f);
        ASSERT_LT(x, 1.0f);
        ++strata[size_t(x * float(n))];
      }
      for (int c : strata) ASSERT_EQ(c, 1) << "scramble " << scramble << ", 1D, " << n << " points";
    }
  }
}

TEST(ProgressiveSequence, ScramblesGiveIndependentPoints) {
  // Point 3 of many pixels' sequences is uniform over the square (an unbiased estimate needs
  // every sample uniform): each of 16 cells gets 1/16 of 4096 pixels, within 5 sigma.
  std::vector<int> cells(16, 0);
  for (uint32_t pixel = 0; pixel < 4096; ++pixel) {
    float u, v;
    progressive_2d(3, pixel, u, v);
    ++cells[size_t(int(v * 4) * 4 + int(u * 4))];
  }
  for (int c : cells) EXPECT_NEAR(c, 256, 5 * std::sqrt(256.0 * 15 / 16));
}

struct AdaptiveRender {
  Film film;
  SampleCounts samples;
  RenderStats stats;
};

AdaptiveRender render_cornell(float noise_threshold, uint32_t seed = 0, bool deterministic = false,
                              GiMode gi = GiMode::ic, int spp = 64) {
  SceneDesc desc = load_desc(source_dir() / "scenes" / "cornell.json");
  desc.camera.width = 96;
  desc.camera.height = 64;
  desc.render.spp = spp;
  desc.render.noise_threshold = noise_threshold;
  desc.render.seed = seed;
  desc.render.gi = gi;
  const Scene scene = load_scene(desc);
  RenderOptions options;
  options.threads = 2;
  options.deterministic = deterministic;
  Renderer renderer(scene, desc, options);
  AdaptiveRender out;
  out.film = renderer.render_frame(out.stats);
  out.samples = renderer.samples_taken();
  return out;
}

// The larger of the luminance differences across pixel (x, y) of `film` (its neighbours left and
// right, above and below; (x, y) not on the border): what tells edges from flat regions.
float luminance_step(const Film& film, int x, int y) {
  return std::max(std::fabs(luminance(film.at(x + 1, y)) - luminance(film.at(x - 1, y))),
                  std::fabs(luminance(film.at(x, y + 1)) - luminance(film.at(x, y - 1))));
}

TEST(AdaptiveRender, TheSeedScramblesThePixelsSequences) {
  // Direct light only, deterministic: the same seed gives the same pixels, and another seed
  // other samples wherever the light reaches (about half the image). The progressive sequences
  // (jitter, point on the light, emitter choice) once ignored the seed: with the emitter choice
  // stratified too, no pixel would have changed.
  const AdaptiveRender a = render_cornell(0.05f, 0, true, GiMode::none);
  const AdaptiveRender again = render_cornell(0.05f, 0, true, GiMode::none);
  const AdaptiveRender other = render_cornell(0.05f, 1, true, GiMode::none);
  ASSERT_EQ(a.film.pixels.size(), other.film.pixels.size());
  const auto same = [](Vec3 p, Vec3 q) { return p.x == q.x && p.y == q.y && p.z == q.z; };
  size_t same_as_again = 0, changed_by_seed = 0;
  for (size_t k = 0; k < a.film.pixels.size(); ++k) {
    same_as_again += same(a.film.pixels[k], again.film.pixels[k]);
    changed_by_seed += !same(a.film.pixels[k], other.film.pixels[k]);
  }
  EXPECT_EQ(same_as_again, a.film.pixels.size());
  EXPECT_GT(changed_by_seed, a.film.pixels.size() / 4);
}

TEST(AdaptiveRender, FlatRegionsStopEarlyEdgesTakeMoreAndTheMeanHolds) {
  const AdaptiveRender fixed = render_cornell(0);
  const AdaptiveRender adaptive = render_cornell(0.05f);
  const int w = fixed.film.width, h = fixed.film.height;
  for (uint32_t n : fixed.samples) ASSERT_EQ(n, 64u);
  EXPECT_LT(adaptive.stats.totals.camera_samples, fixed.stats.totals.camera_samples * 3 / 4);

  // Edges and flat regions, told apart by the converged (fixed) image's luminance steps.
  double edge_samples = 0, flat_samples = 0;
  int edges = 0, flats = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const float l = luminance(fixed.film.at(x, y));
      const float step = luminance_step(fixed.film, x, y);
      const double n = adaptive.samples[size_t(y) * size_t(w) + size_t(x)];
      if (step > 0.5f * std::max(l, 0.05f)) {
        edge_samples += n;
        ++edges;
      } else if (step < 0.02f * std::max(l, 0.05f)) {
        flat_samples += n;
        ++flats;
      }
    }
  ASSERT_GT(edges, 20);
  ASSERT_GT(flats, 200);
  EXPECT_GT(edge_samples / edges, 1.5 * flat_samples / flats)
      << "edges " << edge_samples / edges << " samples, flat " << flat_samples / flats;

  const Vec3 a = fixed.film.mean(), b = adaptive.film.mean();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], a[c], 0.005 * a[c]) << "channel " << c;
}

TEST(AdaptiveRender, DarkFlatRegionsTakeMoreSamplesThanBrightOnesAndTheMeanHolds) {
  // Against a fixed 256-spp render of another seed, the adaptive render at the default threshold:
  // dark flat pixels (linear luminance 0.002-0.02: the shadows, on screen 0.03-0.15) take more
  // samples than bright flat ones (above 0.08), where the linear rule this replaced gave them no
  // more; the image mean stays within 0.5%.
  const AdaptiveRender truth = render_cornell(0, 7, false, GiMode::ic, 256);
  const AdaptiveRender adaptive = render_cornell(RenderSettings{}.noise_threshold);
  const int w = truth.film.width, h = truth.film.height;
  double dark_samples = 0, bright_samples = 0;
  int darks = 0, brights = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const float l = luminance(truth.film.at(x, y));
      const float step = luminance_step(truth.film, x, y);
      if (step > 0.1f * std::max(l, 0.01f)) continue;  // not flat
      const double n = adaptive.samples[size_t(y) * size_t(w) + size_t(x)];
      if (l < 0.02f && l > 0.002f) {
        dark_samples += n;
        ++darks;
      } else if (l > 0.08f) {
        bright_samples += n;
        ++brights;
      }
    }
  // Enough pixels of each kind for the means below (the truth's dark flat pixels: 114 with 3
  // rays at every refined stratum, 99 with refine_rays; its shadows' flatness at 256 spp moves
  // with the records' noise).
  ASSERT_GT(darks, 80);
  ASSERT_GT(brights, 100);
  EXPECT_GT(dark_samples / darks, 1.3 * bright_samples / brights)
      << "dark " << dark_samples / darks << " samples, bright " << bright_samples / brights;
  const Vec3 a = truth.film.mean(), b = adaptive.film.mean();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], a[c], 0.005 * a[c]) << "channel " << c;

  // The same count of samples spread evenly (every pixel the adaptive render's mean, rounded
  // down: fewer in all, so the comparison favours it): the dark flat pixels' error on screen is
  // larger than the adaptive render's.
  const int even_spp = int(double(adaptive.stats.totals.camera_samples) / double(w * h));
  const AdaptiveRender even = render_cornell(0, 0, false, GiMode::ic, even_spp);
  double adaptive_error = 0, even_error = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const float l = luminance(truth.film.at(x, y));
      if (luminance_step(truth.film, x, y) > 0.1f * std::max(l, 0.01f) || !(l < 0.02f && l > 0.002f)) continue;
      const double shown = linear_to_srgb(l);
      adaptive_error += std::pow(linear_to_srgb(luminance(adaptive.film.at(x, y))) - shown, 2);
      even_error += std::pow(linear_to_srgb(luminance(even.film.at(x, y))) - shown, 2);
    }
  EXPECT_LT(adaptive_error, even_error) << "dark flat pixels' sRGB RMSE: adaptive " << std::sqrt(adaptive_error / darks)
                                        << ", " << even_spp << " spp everywhere " << std::sqrt(even_error / darks);
}

}  // namespace
}  // namespace icr::test
