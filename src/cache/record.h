/*
 * record.h: one irradiance-cache record as a value (what the hemisphere sampler produces and
 * insert() consumes). In the cache it is stored structure-of-arrays (octree.h).
 */
#pragma once
#include <cstdint>
#include <cstring>

#include "core/math.h"
#include "core/rng.h"

namespace icr {

struct Record {
  Vec3 position;
  Vec3 normal;
  Vec3 irradiance;           // RGB indirect irradiance
  float radius = 0;          // R_i: harmonic-mean distance, clamped (weights use this)
  Vec3 rot_grad[3];          // rotational gradient per colour channel (Ward & Heckbert 1992)
  Vec3 trans_grad[3];        // translational gradient per colour channel
  uint32_t level = 0;        // bounce level: 0 for camera hits, k for hits k bounces deep
};

// A hash of every field: stored beside the record so that tests can detect a torn read.
inline uint32_t record_checksum(const Record& r) {
  const float fields[] = {r.position.x, r.position.y, r.position.z, r.normal.x, r.normal.y, r.normal.z,
                          r.irradiance.x, r.irradiance.y, r.irradiance.z, r.radius,
                          r.rot_grad[0].x, r.rot_grad[1].y, r.rot_grad[2].z,
                          r.trans_grad[0].x, r.trans_grad[1].y, r.trans_grad[2].z};
  uint32_t h = 0x811c9dc5u ^ r.level;
  for (float f : fields) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    h = hash_combine(h, bits);
  }
  return h;
}

}  // namespace icr
