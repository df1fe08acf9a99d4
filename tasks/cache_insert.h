/*
 * cache_insert.h: the task that stores a computed record. It clamps the record's radius the
 * way production caches do (Tabellion & Lamorlette 2004; Krivanek et al. 2006) and inserts it:
 *  - by the gradient: R <= E / |grad_t E| (luminance), so a record never extrapolates past
 *    the point where its own gradient says irradiance has doubled or vanished;
 *  - by the image: a * R between --min-spacing and --max-spacing pixels, projected at the
 *    record's depth through the camera; where that makes R exceed the gradient's limit, the
 *    translational gradient is scaled down to match instead.
 */
#pragma once
#include "cache/record.h"
#include "tasks/pass_context.h"

namespace icr {

// Clamps record.radius in place and returns the influence radius a * R (world units).
// `chain_length` > 0: the record's point is seen through mirrors or glass, at that distance
// along the camera path; its pixel footprint is then at least the one at that distance (its
// depth along the view axis alone can be tiny or negative).
float clamp_record_radius(const PassContext& pass, Record& record, float chain_length = 0);
void cache_insert(const PassContext& pass, Record& record, float chain_length = 0);

}  // namespace icr
