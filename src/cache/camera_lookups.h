/*
 * camera_lookups.h: the cache's front-end for camera samples' lookups (--lookups sample and
 * pixel): a tile's candidate sets (NearbySets) and a pixel's last answers (PixelAnswers), which
 * tasks/cached_indirect.cpp consults before walking the octree.
 */
#pragma once
#include <cstdint>

#include "cache/candidates.h"
#include "cache/pixel_irradiance.h"

namespace icr {

// How far from the point of its gather a candidate set serves lookups, in pixel footprints at
// that point (more where the surface is seen at a grazing angle). It changes no result, only
// the cost: a larger ball serves more samples (of this pixel and the next ones along the row)
// between gathers, but every lookup then weighs more candidates: 3 balances the two on the
// benchmark Cornell box (perf/lookups).
constexpr float kCandidateReachPixels = 3.0f;

// A tile's candidate sets: the last kSets gathered, so that lookups alternating between places
// far apart each find theirs. A camera path with a glossy or specular event looks up at its hit
// and again where the lobe's ray lands; with one set, such a scene (the classroom's glossy
// floor and desks) gathers afresh at most of its candidate lookups.
//
// Lookups seen through such events may still land far apart every time (a glossy lobe spreads
// its rays over the room): once most of a tile's such lookups found no set to answer them, the
// ones no set covers walk the octree instead of gathering a set that no other lookup would use
// (a gather costs several walks).
class NearbySets {
 public:
  // The set that covers a lookup at x of `level`, or null. `through_events`: the lookup is at a
  // surface seen through a glossy or specular event.
  CandidateSet* covering(Vec3 x, uint32_t level, bool through_events) {
    through_lookups_ += through_events;
    for (int i = 0; i < kSets; ++i)
      if (sets_[i].covers(x, level)) {
        last_used_[i] = ++clock_;
        through_covered_ += through_events;
        return &sets_[i];
      }
    return nullptr;
  }
  // Whether a lookup no set covers should gather one (else walk the octree).
  bool worth_gathering(bool through_events) const {
    return !through_events || through_lookups_ < kTrial || 2 * through_covered_ >= through_lookups_;
  }
  // The set to gather afresh: the one used least recently.
  CandidateSet& least_recent() {
    int oldest = 0;
    for (int i = 1; i < kSets; ++i)
      if (last_used_[i] < last_used_[oldest]) oldest = i;
    last_used_[oldest] = ++clock_;
    return sets_[oldest];
  }
  // Stale (a record was just added to the cache): every lookup's next gather is afresh.
  void invalidate() {
    for (CandidateSet& set : sets_) set.invalidate();
  }

 private:
  static constexpr int kSets = 4;
  static constexpr uint32_t kTrial = 16;  // lookups through events before they may walk
  CandidateSet sets_[kSets];
  uint64_t last_used_[kSets] = {};
  uint64_t clock_ = 0;
  uint32_t through_lookups_ = 0, through_covered_ = 0;
};

// A pixel's last answers (pixel_irradiance.h): one for the surfaces its camera rays hit, one for
// those seen through a glossy or specular event, so that a path with such an event does not
// replace, at every sample, the answer the next sample's own hit would take.
struct PixelAnswers {
  PixelIrradiance seen_directly, seen_through_events;
  PixelIrradiance& for_chain(float chain_length) { return chain_length > 0 ? seen_through_events : seen_directly; }
};

// What a camera sample's lookup may answer from (LookupMode): its tile's candidate sets (null:
// walk the octree) and its pixel's last answers (null: interpolate every sample).
struct CameraLookups {
  NearbySets* nearby = nullptr;
  PixelAnswers* pixel = nullptr;
};

}  // namespace icr
