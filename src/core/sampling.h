/*
 * sampling.h: stratified and cosine-weighted hemisphere sampling, uniform triangle and cone
 * sampling, and the sample sequences of a pixel (stratified, progressive). Pure functions over
 * unit-square samples; the power heuristic that weighs two sampling strategies.
 */
#pragma once
#include <cstdint>

#include "core/math.h"

namespace icr {

// Cosine-weighted direction in the local frame (z up) from a unit-square sample (u, v):
// sin^2(theta) = u, phi = 2 pi v. pdf = cos(theta) / pi.
Vec3 cosine_hemisphere(float u, float v);

// Uniform point on a triangle with barycentrics (b0, b1) from (u, v) (Heitz 2019 low-distortion map).
void uniform_triangle(float u, float v, float& b0, float& b1);

// Uniform direction in a cone of half-angle with cosine cos_max around +z.
Vec3 uniform_cone(float u, float v, float cos_max);
// The same cone given by its height 1 - cos_max, which keeps its digits for narrow cones.
Vec3 uniform_cone_from_height(float u, float v, float one_minus_cos_max);

// The power heuristic (Veach 1997, beta 2): the multiple-importance weight of a sample drawn
// with pdf `chosen` where another strategy would have drawn it with pdf `other`.
inline float power_heuristic(float chosen, float other) {
  const float a = chosen * chosen, b = other * other;
  return a > 0 ? a / (a + b) : 0.0f;
}

// Stratum (sx, sy) of an n x n grid for sample index i of a pixel, scrambled per pixel so that
// neighbouring pixels do not share stratum order.
void stratum_2d(int i, int n, uint32_t scramble, int& sx, int& sy);

// Point i of a progressive 2D sequence in [0, 1)^2: Sobol's first two dimensions, Owen-scrambled
// per `scramble` (Burley 2020). Every prefix of 2^k points is a (0,k,2)-net: one point in each
// cell of every 2^a x 2^(k-a) grid, rows and columns alike. So a pixel may stop after any round
// (adaptive sampling), where stratum_2d's strata are even only once all n*n are taken. Roberts'
// R2 leaves gaps of 3/64 in its second coordinate at 64 points (0.5698 is close to 4/7): a
// pixel under a horizontal edge, such as a light's, is off by a sample in 64.
void progressive_2d(uint32_t i, uint32_t scramble, float& u, float& v);

// Point i of a progressive 1D sequence in [0, 1) (van der Corput's, Owen-scrambled per
// `scramble`): every prefix of 2^k points takes each of 2^k equal strata once.
float progressive_1d(uint32_t i, uint32_t scramble);

// A jittered sample in stratum i of n strata of [0, 1) (jitter in [0, 1)), the strata visited in
// an order rotated per `scramble`: n consecutive i cover every stratum once.
float stratified_1d(int i, int n, uint32_t scramble, float jitter);

}  // namespace icr
