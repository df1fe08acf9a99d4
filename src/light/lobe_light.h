/*
 * lobe_light.h: the direct light a glossy (normalized Phong, scene/bsdf.h) lobe reflects
 * towards wo, by multiple importance sampling of two strategies with the power heuristic
 * (Veach 1997):
 * - light sampling: one direction from each emitter strategy (Lights::Strategy: area, sun,
 *   sky), counted as f cos L / p_light with weight p_light^2 / (p_light^2 + p_lobe^2);
 * - lobe sampling: the lobe's own ray, the emitter it reaches (or, where it escapes, the sky and
 *   the sun's disc) counted with the complementary weight p_lobe^2 / (p_lobe^2 + p_light^2).
 * Each emitter kind is its own integrand with its own light strategy, so the weights pair the
 * lobe with that kind's strategy alone. Point and spot lights (delta lights) have light
 * sampling only: the lobe evaluated at the light's direction, unweighted (Lights::point_reflected),
 * part of the light half, and added to lobe sampling alone too (which cannot reach them). The camera path (gi/camera_path.cpp) uses the halves,
 * since the lobe's ray goes on as the path; lobe_direct() combines them into one estimator, or
 * gives either strategy alone and unweighted (for the tests).
 */
#pragma once
#include "accel/accel.h"
#include "accel/surface.h"
#include "light/lights.h"
#include "scene/bsdf.h"

namespace icr {

// Light sampling's half at glossy vertex sp (wo towards the viewer): every strategy the scene
// has, one direction each from `s`; `weighted` false counts them without MIS weights; plus the
// point and spot lights, each with its shadow ray (never weighted).
Vec3 lobe_light_sampled(const Lights& lights, const PhongLobe& lobe, const SurfacePoint& sp, Vec3 wo,
                        const LightSample& s, RayCounts& counts, bool weighted = true);

// Lobe sampling's half: the MIS weight of the emission the lobe's ray (direction wi, lobe pdf
// `lobe_pdf`) from sp reaches at point q of emissive triangle `tri`,
float lobe_hit_weight(const Lights& lights, const SurfacePoint& sp, float lobe_pdf, uint32_t tri, Vec3 q, Vec3 wi);
// and the radiance it brings where it escapes in `dir`: the sky and the sun's disc, weighted.
Vec3 lobe_escaped(const Lights& lights, const SurfacePoint& sp, float lobe_pdf, Vec3 dir);

enum class LobeTechnique { mis, light_only, lobe_only };
// One estimate of the direct light the lobe reflects: light sample `s`, lobe sample (u, v).
Vec3 lobe_direct(const Lights& lights, const Accel& accel, const PhongLobe& lobe, const SurfacePoint& sp, Vec3 wo,
                 const LightSample& s, float u, float v, RayCounts& counts, LobeTechnique technique = LobeTechnique::mis);

}  // namespace icr
