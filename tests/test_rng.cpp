/*
 * test_rng.cpp: the counter-based random numbers of core/rng.h.
 *  - A stream is a function of its key (a, b, c) alone: the same key gives the same numbers,
 *    whatever else was drawn in between; different keys (each part, and a and b swapped) give
 *    different streams.
 *  - uniform() is k / 2^24 for an integer k in [0, 2^24): in [0, 1), never 1.
 *  - Over many draws the moments are those of U(0, 1): mean 1/2, variance 1/12, and
 *    E[U_i U_{i+1}] = 1/4 both along a stream and across streams of neighbouring keys (pixels).
 *    Tolerances are six standard errors of each estimate (given in place).
 *  - hash_u32 is a bijection (a composition of invertible steps), so distinct inputs never
 *    collide.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "core/rng.h"

namespace icr {
namespace {

std::array<uint32_t, 4> head(Rng rng) {
  std::array<uint32_t, 4> out;
  for (uint32_t& v : out) v = rng.next_u32();
  return out;
}

TEST(Rng, SameKeySameStream) {
  const std::vector<std::array<uint32_t, 3>> keys = {{0, 0, 0}, {1, 2, 3}, {0xffffffffu, 7, 0xca3e}, {123456, 0, 99}};
  for (const auto& [a, b, c] : keys) {
    Rng first(a, b, c);
    std::vector<uint32_t> drawn;
    for (int i = 0; i < 1000; ++i) drawn.push_back(first.next_u32());
    Rng other(a + 1, b, c);  // drawing from another stream meanwhile changes nothing
    for (int i = 0; i < 100; ++i) other.next_u32();
    Rng second(a, b, c);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(second.next_u32(), drawn[size_t(i)]) << "draw " << i;
  }
  // Default key parts are 0.
  EXPECT_EQ(head(Rng(5)), head(Rng(5, 0, 0)));
  EXPECT_EQ(head(Rng(5, 6)), head(Rng(5, 6, 0)));
}

TEST(Rng, DifferentKeysDifferentStreams) {
  // 32 x 32 x 4 keys as the renderer forms them (pixel, sample, purpose): the first four draws
  // (128 bits) of every stream are distinct.
  std::set<std::array<uint32_t, 4>> heads;
  for (uint32_t a = 0; a < 32; ++a)
    for (uint32_t b = 0; b < 32; ++b)
      for (uint32_t c : {0u, 1u, 0xca3eu, 0xca3eu + 0x9e3779b9u})
        heads.insert(head(Rng(a, b, c)));
  EXPECT_EQ(heads.size(), 32u * 32u * 4u);
  // The parts are not interchangeable.
  EXPECT_NE(head(Rng(1, 2)), head(Rng(2, 1)));
  EXPECT_NE(head(Rng(1, 0, 2)), head(Rng(1, 2, 0)));
  EXPECT_NE(head(Rng(0, 1, 0)), head(Rng(0, 0, 1)));
}

TEST(Rng, UniformIsAMultipleOfTwoToTheMinus24InZeroToOne) {
  Rng rng(31337, 1, 2);
  float lo = 1, hi = 0;
  for (int i = 0; i < 1000000; ++i) {
    const float u = rng.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    const float k = u * 16777216.0f;  // exact: a power-of-two scale
    ASSERT_EQ(k, std::floor(k)) << u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  // 10^6 draws of 2^24 values: the extremes lie within about 2^24 / 10^6 = 17 steps of the ends.
  EXPECT_LT(lo, 1e-4f);
  EXPECT_GT(hi, 1.0f - 1e-4f);
}

TEST(Rng, UniformMomentsAlongAStream) {
  constexpr int kN = 1000000;
  Rng rng(2024, 5, 0xca3e);
  double sum = 0, sq = 0, lag = 0;
  float previous = rng.uniform();
  std::array<int, 64> bins{};
  for (int i = 0; i < kN; ++i) {
    const float u = rng.uniform();
    sum += u;
    sq += (double(u) - 0.5) * (double(u) - 0.5);
    lag += double(u) * previous;
    previous = u;
    ++bins[size_t(u * 64)];
  }
  // sd of the mean sqrt(1/12 / N) = 2.9e-4; of the variance sqrt((1/80 - 1/144) / N) = 7.5e-5;
  // of the lag product sqrt((1/9 - 1/16) / N) = 2.2e-4.
  EXPECT_NEAR(sum / kN, 0.5, 6 * 2.9e-4);
  EXPECT_NEAR(sq / kN, 1.0 / 12.0, 6 * 7.5e-5);
  EXPECT_NEAR(lag / kN, 0.25, 6 * 2.2e-4);
  // Chi-square over 64 equal bins: 63 degrees of freedom, mean 63, sd sqrt(126) = 11.2.
  double chi = 0;
  const double expected = double(kN) / 64;
  for (int c : bins) chi += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi, 63 + 6 * 11.2);
}

TEST(Rng, NeighbouringKeysAreUncorrelated) {
  // Pixel keys are consecutive integers: the first draws of streams k and k + 1 must be
  // independent. sd of the mean of 10^5 products: sqrt(7/144 / 10^5) = 7e-4.
  constexpr int kN = 100000;
  double product = 0, sum = 0;
  float previous = Rng(0, 0, 7).uniform();
  for (uint32_t key = 1; key <= uint32_t(kN); ++key) {
    const float u = Rng(key, 0, 7).uniform();
    product += double(u) * previous;
    sum += u;
    previous = u;
  }
  EXPECT_NEAR(product / kN, 0.25, 6 * 7e-4);
  EXPECT_NEAR(sum / kN, 0.5, 6 * std::sqrt(1.0 / 12 / kN));
  // Consecutive sample indices within a pixel likewise.
  product = 0;
  previous = Rng(77, 0).uniform();
  for (uint32_t sample = 1; sample <= uint32_t(kN); ++sample) {
    const float u = Rng(77, sample).uniform();
    product += double(u) * previous;
    previous = u;
  }
  EXPECT_NEAR(product / kN, 0.25, 6 * 7e-4);
}

TEST(HashU32, IsInjective) {
  std::vector<uint32_t> values;
  values.reserve(1 << 20);
  for (uint32_t v = 0; v < (1u << 20); ++v) values.push_back(hash_u32(v));
  for (uint32_t v : {0xffffffffu, 0x80000000u, 0x7fffffffu}) values.push_back(hash_u32(v));
  std::sort(values.begin(), values.end());
  EXPECT_EQ(std::adjacent_find(values.begin(), values.end()), values.end());
}

}  // namespace
}  // namespace icr
