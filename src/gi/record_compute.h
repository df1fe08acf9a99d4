/*
 * record_compute.h: computing one irradiance record by stratified cosine-weighted hemisphere
 * sampling (M x N strata, M ~ sqrt(rays / pi), N ~ pi M as in Ward 1988).
 *
 * Each hemisphere ray that hits a surface brings back the radiance that surface reflects:
 * kd / pi * (direct irradiance + with more bounces, its own indirect irradiance from the
 * cache one level deeper). Emission seen by hemisphere rays is not counted: the camera hit's
 * direct lighting holds it. The sky is the other way round: a ray that escapes brings the sky's
 * radiance, and the point's direct lighting leaves the sky out (see Lights::Sky), so smooth
 * skylight is cached and interpolated instead of sampled per pixel. A hemisphere ray sees only
 * the diffuse part Kd of what it hits (no caustics through mirrors or glass), and a cut-out's
 * holes (accel.h).
 *
 * From the same samples: the harmonic-mean distance R and the rotational and translational
 * irradiance gradients (Ward & Heckbert 1992, cosine-weighted form).
 *
 * Bright strata (refine_bright_strata): a small bright source (a sunlit patch, a lamp) that one
 * stratum's ray happened to hit is likely to reach into the neighbouring strata too, whose rays
 * may have missed it. Once every stratum has its first ray, a stratum takes more rays when one
 * of its 8 neighbours brought a luminance above kBrightRatio times the mean of the strata other
 * than itself: one ray per whole multiple of that threshold the brightest neighbour reaches, up
 * to kRefineRays (1 from 8 times the mean, 2 from 16, 3 from 24). What a stratum's extra rays
 * can take out of the record's error grows with the bright neighbour's share of the total,
 * while each ray costs the same: a neighbour just over the threshold paid for 3 rays where
 * bright strata are many and moderate (the conference room under six lamps: 13% of the
 * render's CPU for 2.5% of its blotch error), while a small strong source keeps all 3. The choice never reads the stratum's own first ray, so its
 * rays stay independent of it and the stratum's mean over all its rays stays unbiased (a choice
 * that read its own ray would pull exactly the lucky strata back). A refined stratum's radiance
 * is the mean of its rays, its distance their harmonic mean, and the rotational gradient's
 * integrand L tan(theta) the mean over its rays, so the gradients use the same estimate.
 */
#pragma once
#include <functional>
#include <vector>

#include "accel/surface.h"

#include "cache/record.h"
#include "gi/context.h"

namespace icr {

// Indirect irradiance at a secondary hit, one bounce level deeper (from the cache).
using DeeperIndirect = std::function<Vec3(const SurfacePoint&, uint32_t level)>;

struct HemisphereLayout {
  int theta = 0, phi = 0;  // M, N
};
HemisphereLayout hemisphere_layout(int rays);

// Radiance gathered per stratum, with hit distances; the input to the record formulas.
struct HemisphereSamples {
  HemisphereLayout layout;
  std::vector<Vec3> radiance;   // [j * N + k]
  std::vector<float> distance;  // [j * N + k], +inf for a miss
  std::vector<float> sin2;      // sampled sin^2(theta) per stratum (its cosine-weighted coordinate)
  std::vector<float> phi;       // sampled azimuth per stratum
  // Where refine_bright_strata gave a stratum more rays: their count (empty: one ray each), and
  // the mean of L tan(theta) over them (the rotational gradient's integrand).
  std::vector<uint8_t> rays;
  std::vector<Vec3> rot_integrand;
};

// The record formulas on gathered samples (pure; unit-tested). `frame` is the record's frame.
Record record_from_samples(const HemisphereSamples& s, const Frame& frame, Vec3 position);

// Traces the hemisphere rays for strata rows [row_begin, row_end) into `out`, with random
// streams keyed by `seed` (see record_seed).
void gather_hemisphere_rows(const ShadingContext& ctx, const SurfacePoint& sp, uint32_t level, uint32_t seed,
                            int row_begin, int row_end, const DeeperIndirect* deeper, HemisphereSamples& out,
                            RayCounts& counts);

// More rays in the strata next to bright ones (see above), after every row is gathered; the
// same seed as the rows'. Returns the rays added.
constexpr float kBrightRatio = 8;
constexpr int kRefineRays = 3;
// The rays a stratum adds for a brightest neighbour `over_threshold` times kBrightRatio times
// the others' mean: none up to 1, then its whole part, up to kRefineRays (see above).
int refine_rays(double over_threshold);
int refine_bright_strata(const ShadingContext& ctx, const SurfacePoint& sp, uint32_t level, uint32_t seed,
                         const DeeperIndirect* deeper, HemisphereSamples& samples, RayCounts& counts);

// Sizes `samples` for `rays` rays.
HemisphereSamples make_hemisphere_samples(int rays);

// Deterministic seed for a record at this point (independent of thread and order).
uint32_t record_seed(Vec3 p, uint32_t level, uint32_t render_seed);

}  // namespace icr
