/*
 * neighbour_clamp.h: neighbour clamping of record radii (Krivanek, Bouatouch, Pattanaik & Zara
 * 2006, "Making radiance and irradiance caching practical: adaptive caching and neighbor
 * clamping"; Krivanek & Gautron 2009, section 5.2). Every record's R obeys the triangle
 * inequality with its neighbours':
 *     R_i <= R_j + |x_i - x_j|
 * as the distance to the nearest surface does. Without it a record in the open (large R, and
 * bright: it sees much of the scene) reaches over the smaller, darker records near an occluder,
 * whose own reach is small, and its weight there is large: interpolation leans towards the bright
 * records wherever R and E vary together. Sponza-sun at defaults (300x200, 2 seeds): the
 * interpolated indirect light of sun-shadowed pixels was 2.5% above the path-traced reference
 * and a record at every pixel 0.1%; every record at 8 pixels' reach also 0.0% (issue 29).
 *
 * When a record is stored, its radius is clamped by every neighbour, and every neighbour's by
 * it (both ways, as the paper does: the records made first are the large ones, since they make
 * the lookups near the occluder hit). Neighbours: records of the same bounce level whose sphere
 * of validity meets the ball of radius R_i around x_i, facing within the lookup's normal
 * tolerance (sqrt(1 - n_i . n_j) < a). Neither clamp takes a radius below its floor, the
 * smallest the image allows at its point (--min-spacing), nor raises one.
 */
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>

#include "core/math.h"

namespace icr {

// The smallest radius R (not a R) a record at this point may have: --min-spacing's, there.
using RadiusFloor = std::function<float(Vec3 position)>;

// Whether records (x_j, n_j) and (x_i, n_i) clamp each other at accuracy a (normals alone; the
// caller has found x_j near x_i).
inline bool clamping_neighbours(Vec3 ni, Vec3 nj, float accuracy) {
  return std::sqrt(std::max(0.0f, 1.0f - dot(ni, nj))) < accuracy;
}

// R clamped by a neighbour of radius `neighbour_radius` at `distance`, never below `floor`
// (nor above R).
inline float clamped_radius(float radius, float neighbour_radius, float distance, float floor) {
  return std::max(std::min(radius, neighbour_radius + distance), std::min(radius, floor));
}

}  // namespace icr
