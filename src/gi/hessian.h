/*
 * hessian.h: a record's radius from a second-order (Hessian) bound on how its irradiance changes
 * as its point moves along the surface: `--error-metric hessian`, the default, beside Ward's
 * harmonic-mean distance (`ward`, the paper's). Issue 13; perf/error_metric measures the two.
 *
 * The model follows Jarosz et al. 2012 ("Theory, analysis and applications of 2D global
 * illumination") and Schwarzhaupt, Jensen & Jarosz 2012 ("Practical Hessian-based error control
 * for irradiance caching"): each hemisphere stratum is a small patch at its hit distance d,
 * facing the record's point, carrying the stratum's share pi / (M N) of the projected solid
 * angle and its radiance. Moving the point by t in the tangent plane changes that patch's
 * projected solid angle by (1/2) t^T H_i t, with
 *     H_i = (pi / (M N d^2)) (16 u u^T - 4 I),    u = (sin theta cos phi, sin theta sin phi)
 * (patch_curvature; derived in hessian.cpp, checked against finite differences in test_hessian).
 *
 * The bound. Summed with signs, the H_i of a closed uniform environment cancel (irradiance there
 * is constant), so the bound sums magnitudes |H_i|, each weighted by the largest radiance among
 * the stratum and its four neighbours: a stratum next to a different one may show either as the
 * point moves, so a black occluder in front of a bright wall counts at its edges (the robustness
 * to black occluders that Schwarzhaupt et al. ask of a radiometric metric), while the inside of
 * a uniformly dark region counts for nothing. Over E = (pi / (M N)) sum L_i this is a bound on
 * the relative curvature, H_rel = sum w_i |K_i| / d_i^2 / sum L_i (K_i: patch_curvature_magnitude).
 * The gradient-corrected estimate's error at offset t is second order, (1/2) t^T H t.
 *
 * The radius: R = sqrt(4.5 / lambda_max(H_rel)), scaled so that Ward's split sphere (uniform
 * radiance, every hit at distance d) gives R = d as the harmonic mean does. The influence radius
 * is then a R, clamped by the gradient and the image as for Ward's (cache_insert.h). Round: the
 * record reaches as far as its shortest axis allows. Elliptical records (a reach per
 * eigenvector, up to 4:1) need more records than round ones at equal error, so the cache
 * keeps one radius. Not built: the
 * occlusion terms of Schwarzhaupt et al.'s full Occlusion Hessian (the neighbour rule above
 * stands in for them).
 */
#pragma once
#include "gi/record_compute.h"

namespace icr {

// A symmetric 2x2 matrix [[xx, xy], [xy, yy]] in the record's tangent frame.
struct Sym2 {
  double xx = 0, xy = 0, yy = 0;
  double largest_eigenvalue() const;
};

// The second derivative in t of a facing patch's projected solid angle, per unit projected
// solid angle and per unit 1/d^2, for the direction with sin^2(theta) = sin2 and azimuth phi in
// the record's frame: 16 u u^T - 4 I. Signed.
Sym2 patch_curvature(float sin2, float phi);

// Its magnitude: the same eigenvectors with the eigenvalues made positive.
Sym2 patch_curvature_magnitude(float sin2, float phi);

// The bound on the relative curvature of the record's irradiance (1 / length^2), H_rel above.
// Zero when no stratum hit anything or every radiance is 0.
Sym2 relative_curvature_bound(const HemisphereSamples& samples);

// The record's radius R from that bound. Where it is 0: a record whose every stratum brought
// radiance 0 takes the harmonic-mean distance of its hits (Ward's R: a dark record in a gap
// would otherwise reach as far as the image allows, over its lit neighbours on the same
// plane; the classroom's 2% of such records made its largest blotches), and one that hit
// nothing 1e30, as Ward's. `limit_dark` false keeps the all-dark record unlimited too: on a
// surface whose diffuse part is a faint remainder (Material::faint_diffuse), the 0 it would
// carry over lit neighbours shows as a few percent of their light, while the limit's spacing
// multiplies the records where everything is dark (the glass spheres under the water).
float hessian_radius(const HemisphereSamples& samples, bool limit_dark = true);

}  // namespace icr
