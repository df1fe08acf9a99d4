/*
 * cache_insert.h: the task that stores a computed record. It clamps the record's radius the
 * way production caches do (Tabellion & Lamorlette 2004; Krivanek et al. 2006) and inserts it:
 *  - by the gradient: R <= E / |grad_t E| (luminance), so a record never extrapolates past
 *    the point where its own gradient says irradiance has doubled or vanished;
 *  - by the image: a * R between --min-spacing and --max-spacing pixels, projected at the
 *    record's depth through the camera; where that makes R exceed the gradient's limit, the
 *    translational gradient is scaled down to match instead.
 * Then, unless --no-neighbour-clamp, the cache clamps it and its neighbours by each other
 * (neighbour_clamp.h). In a deterministic pass the record goes to the tile's own records
 * instead of the cache, and is clamped when the pass's end publishes it.
 */
#pragma once
#include "cache/record.h"
#include "tasks/pass_context.h"

namespace icr {

// The smallest radius R the image allows at a point (--min-spacing pixels of reach there): the
// floor of neighbour clamping (neighbour_clamp.h). A record seen through mirrors or glass may
// have a larger floor of its own (clamp_record_radius's chain length); this one ignores it.
RadiusFloor image_radius_floor(const PassContext& pass);

// Clamps record.radius in place and returns the influence radius a * R (world units).
// `chain_length` > 0: the record's point is seen through mirrors or glass, at that distance
// along the camera path; its pixel footprint is then at least the one at that distance (its
// depth along the view axis alone can be tiny or negative).
float clamp_record_radius(const PassContext& pass, Record& record, float chain_length = 0);
void cache_insert(const PassContext& pass, Record& record, float chain_length = 0);

}  // namespace icr
