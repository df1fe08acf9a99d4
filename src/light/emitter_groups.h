/*
 * emitter_groups.h: the scene's emissive triangles grouped into emitters, and the choice of an
 * emitter by what it can give a shading point.
 *
 * A group is a connected piece of one emissive material (triangles that share a vertex
 * position): a quad light, a lamp, a tessellated sphere. Per group: its triangles with their
 * power shares, a bounding sphere, its power, whether it is flat (one plane, one-sided) and
 * whether it is sampled through its bounding cone (it fills much of its bounding sphere, as a
 * sphere or a box does, so directions in the cone mostly hit it).
 *
 * Choice: a point weighs each group by power over squared distance (the distance clamped to the
 * group's radius) and gives zero to a group that cannot light it: its bounding box entirely on
 * or below the point's tangent plane, or flat and facing away. Every group that can light the point keeps a weight
 * above zero, so the estimators stay unbiased. Scenes with more than kWeighedGroups groups use
 * the power shares alone (weighing them all would cost more than it saves).
 *
 * Every light sample weighs every group (conference: 6% of its CPU went here), so the weighing
 * reads a copy of the groups' few fields in columns (Columns), four groups a lane, branch-free,
 * instead of a call per group over the whole EmitterGroup; weight() is the same formula for one
 * group, kept as the reference the tests hold the loop to, bit for bit.
 */
#pragma once
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace icr {

struct EmitterGroup {
  uint32_t first = 0, count = 0;  // range in EmitterGroups::triangles
  Vec3 center;                    // of the bounding sphere, which is the box's
  float radius = 0;
  Vec3 half_extent;               // of the bounding box
  double power = 0;               // sum of area * emitted luminance
  bool flat = false;              // all triangles in one plane with one facing
  Vec3 plane_normal;              // where flat: the side it emits to
  float plane_offset = 0;         // where flat: dot(plane_normal, x) on the plane
  bool cone_sampled = false;      // fills its bounding sphere enough for cone sampling
};

struct GroupChoice {
  uint32_t group = 0;
  float probability = 0;  // 0: no group can light the point
  float pick = 0;         // the pick number rescaled to [0, 1) within the chosen group's share
};

class EmitterGroups {
 public:
  static constexpr size_t kWeighedGroups = 64;

  explicit EmitterGroups(const Scene& scene);

  struct Triangle {
    uint32_t tri;
    float area;
    float cdf;  // cumulative power share within its group, the group's last entry 1
    float pmf;  // power share within its group
  };

  bool empty() const { return groups_.empty(); }
  const std::vector<EmitterGroup>& groups() const { return groups_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  // The group of an emissive triangle, or kNone for one that emits nothing.
  static constexpr uint32_t kNone = 0xffffffffu;
  uint32_t group_of(uint32_t tri) const { return group_of_[tri]; }
  // The entry of an emissive triangle (one whose group_of is not kNone).
  const Triangle& triangle_of(uint32_t tri) const { return triangles_[entry_of_[tri]]; }
  // An entry's corners, unit geometric normal and emission, copied from the scene (the same
  // values): a light sample reads them here, one cache line, instead of through the scene's
  // index, position and material arrays and a normal computed again per sample.
  struct Geometry {
    Vec3 a, b, c, normal, ke;
  };
  const Geometry& geometry(const Triangle& t) const { return geometry_[size_t(&t - triangles_.data())]; }

  // The group that a point at p with unit normal n samples, for a pick number in [0, 1).
  GroupChoice choose(Vec3 p, Vec3 n, float pick) const;
  // The probability that choose() returns group g at (p, n): the pmf tests check it sums to 1.
  float probability(uint32_t g, Vec3 p, Vec3 n) const;
  // A triangle of group g by power, for a number u in [0, 1), which it rescales to [0, 1) within
  // the triangle's share: the first coordinate of a light sample both chooses the triangle and
  // places the point in it, so a pixel's stratified points stay stratified over the whole
  // group (a separate choice would give each triangle of a quad an uneven subset of them).
  const Triangle& triangle_by_power(const EmitterGroup& g, float& u) const;
  // Group g's weight at (p, n) computed alone: the reference for the columns' loop (weigh).
  float weight(uint32_t g, Vec3 p, Vec3 n) const;

 private:
  // The fields weigh() reads, one column per field over the weighed groups, padded to a
  // multiple of 4 (weigh's lanes) by entries that weigh 0. A group that is not flat has a zero
  // normal and an offset of -inf, so its facing test never rejects it.
  struct Columns {
    std::vector<float> cx, cy, cz, hx, hy, hz, radius2, nx, ny, nz, offset;
    std::vector<double> power;
  };
  // Every group's weight at (p, n) into w (kWeighedGroups entries, a multiple of 4), four
  // groups at a time, and their sum, added in group order as choose() and probability() did.
  float weigh(Vec3 p, Vec3 n, float* w) const;
  float power_share(uint32_t g) const;  // the static choice's probability of group g

  std::vector<EmitterGroup> groups_;
  std::vector<Triangle> triangles_;     // grouped: each group's range is contiguous
  std::vector<uint32_t> group_of_;      // per scene triangle
  std::vector<uint32_t> entry_of_;      // per scene triangle: its index in triangles_ (emissive ones)
  std::vector<Geometry> geometry_;      // per entry of triangles_
  std::vector<float> power_cdf_;        // per group: the static choice beyond kWeighedGroups
  Columns columns_;                     // up to kWeighedGroups groups; empty beyond
};

}  // namespace icr
