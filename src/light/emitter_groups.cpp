/*
 * emitter_groups.cpp: see emitter_groups.h.
 */
#include "light/emitter_groups.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace icr {
namespace {

// Union-find over emissive triangles, with path halving.
struct DisjointSets {
  std::vector<uint32_t> parent;
  explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

// A vertex position and material as a key: loaders may duplicate shared vertices, so
// triangles are joined by equal positions, not by equal indices.
struct CornerKey {
  uint32_t bits[3];
  uint32_t material;
  bool operator==(const CornerKey& o) const { return std::memcmp(this, &o, sizeof o) == 0; }
};
struct CornerKeyHash {
  size_t operator()(const CornerKey& k) const {
    size_t h = k.material;
    for (uint32_t b : k.bits) h = h * 0x9e3779b97f4a7c15ull + b;
    return h;
  }
};

float emitted_luminance(const Material& m) { return luminance(m.ke) > 0 ? luminance(m.ke) : max_component(m.ke); }

double triangle_power(const Scene& scene, const EmitterGroups::Triangle& t) {
  return double(t.area) * double(emitted_luminance(scene.material(t.tri)));
}

// Bounding sphere, flatness and cone suitability of the triangles in g's range.
void describe_group(const Scene& scene, const std::vector<EmitterGroups::Triangle>& tris, EmitterGroup& g) {
  Bounds box;
  double area = 0;
  for (uint32_t i = g.first; i < g.first + g.count; ++i) {
    for (int c = 0; c < 3; ++c) box.extend(scene.vertex(tris[i].tri, c));
    area += tris[i].area;
  }
  g.center = (box.lo + box.hi) * 0.5f;
  g.half_extent = box.extent() * 0.5f;
  float radius = 0;
  for (uint32_t i = g.first; i < g.first + g.count; ++i)
    for (int c = 0; c < 3; ++c) radius = std::max(radius, length(scene.vertex(tris[i].tri, c) - g.center));
  // Slack for float rounding in the cone's construction: the cone must hold every triangle.
  g.radius = radius * (1 + 1e-3f) + 1e-6f * max_abs_component(g.center);

  const Vec3 n0 = scene.geometric_normal(tris[g.first].tri);
  const float offset0 = dot(n0, scene.vertex(tris[g.first].tri, 0));
  g.flat = true;
  for (uint32_t i = g.first; i < g.first + g.count && g.flat; ++i) {
    if (dot(scene.geometric_normal(tris[i].tri), n0) < 0.9999f) g.flat = false;
    for (int c = 0; c < 3; ++c)
      if (std::fabs(dot(n0, scene.vertex(tris[i].tri, c)) - offset0) > 1e-3f * g.radius) g.flat = false;
  }
  g.plane_normal = n0;
  g.plane_offset = offset0;
  // A sphere fills about all of its bounding sphere's area, a cube 64%, a thin tube or a
  // flat quad far less: only the first kind gain from sampling directions in the cone.
  g.cone_sampled = !g.flat && area >= 0.4 * 4 * kPi * double(g.radius) * double(g.radius);
}

template <class Columns>
void fill_columns(const std::vector<EmitterGroup>& groups, Columns& c) {
  for (const EmitterGroup& g : groups) {
    c.cx.push_back(g.center.x), c.cy.push_back(g.center.y), c.cz.push_back(g.center.z);
    c.hx.push_back(g.half_extent.x), c.hy.push_back(g.half_extent.y), c.hz.push_back(g.half_extent.z);
    c.radius2.push_back(g.radius * g.radius);
    const Vec3 normal = g.flat ? g.plane_normal : Vec3(0);
    c.nx.push_back(normal.x), c.ny.push_back(normal.y), c.nz.push_back(normal.z);
    c.offset.push_back(g.flat ? g.plane_offset : -std::numeric_limits<float>::infinity());
    c.power.push_back(g.power);
  }
  // Padding to whole lanes of four: behind a plane at +inf, so they weigh 0.
  while (c.cx.size() % 4 != 0) {
    for (auto* column : {&c.cx, &c.cy, &c.cz, &c.hx, &c.hy, &c.hz, &c.nx, &c.ny, &c.nz}) column->push_back(0);
    c.radius2.push_back(1);
    c.offset.push_back(std::numeric_limits<float>::infinity());
    c.power.push_back(0);
  }
}

// Four float lanes and two double lanes (GCC's and Clang's vector extensions). Each lane does
// the scalar operation, in weight()'s order (no reassociation, no fused multiply-add on this
// target), so every lane's result has weight()'s bits.
typedef float F4 __attribute__((vector_size(16)));
typedef double D2 __attribute__((vector_size(16)));
F4 splat(float x) { return F4{x, x, x, x}; }
F4 load4(const float* x) {
  F4 v;
  std::memcpy(&v, x, sizeof v);
  return v;
}
D2 load2(const double* x) {
  D2 v;
  std::memcpy(&v, x, sizeof v);
  return v;
}

}  // namespace

EmitterGroups::EmitterGroups(const Scene& scene)
    : group_of_(scene.triangle_count(), kNone), entry_of_(scene.triangle_count(), kNone) {
  std::vector<Triangle> emissive;
  for (uint32_t t = 0; t < scene.triangle_count(); ++t) {
    if (!scene.material(t).emissive()) continue;
    const Vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
    const float area = 0.5f * length(cross(b - a, c - a));
    if (area > 0) emissive.push_back({t, area, 0, 0});
  }
  DisjointSets sets(emissive.size());
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> first_with_corner;
  for (uint32_t i = 0; i < emissive.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      CornerKey key{};
      const Vec3 corner = scene.positions[scene.indices[3 * size_t(emissive[i].tri) + size_t(c)]] + Vec3(0.0f);  // -0 as +0
      std::memcpy(key.bits, &corner, sizeof key.bits);
      key.material = scene.tri_material[emissive[i].tri];
      const auto [it, inserted] = first_with_corner.emplace(key, i);
      if (!inserted) sets.unite(i, it->second);
    }
  }
  // Groups in order of their first triangle, each group's triangles contiguous.
  std::vector<uint32_t> order(emissive.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<uint32_t> root_first(emissive.size(), kNone);
  for (uint32_t i = 0; i < emissive.size(); ++i) {
    uint32_t& first = root_first[sets.find(i)];
    if (first == kNone) first = i;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return root_first[sets.find(a)] < root_first[sets.find(b)]; });
  for (uint32_t i = 0; i < order.size(); ++i) {
    const Triangle& t = emissive[order[i]];
    if (i == 0 || sets.find(order[i]) != sets.find(order[i - 1])) {
      groups_.emplace_back();
      groups_.back().first = i;
    }
    EmitterGroup& g = groups_.back();
    ++g.count;
    g.power += triangle_power(scene, t);
    triangles_.push_back(t);
    group_of_[t.tri] = uint32_t(groups_.size() - 1);
    entry_of_[t.tri] = uint32_t(triangles_.size() - 1);
  }
  double total_power = 0;
  for (EmitterGroup& g : groups_) {
    describe_group(scene, triangles_, g);
    double cumulative = 0;
    for (uint32_t i = g.first; i < g.first + g.count; ++i) {
      const double share = triangle_power(scene, triangles_[i]) / g.power;
      cumulative += share;
      triangles_[i].pmf = float(share);
      triangles_[i].cdf = float(cumulative);
    }
    triangles_[g.first + g.count - 1].cdf = 1.0f;
    total_power += g.power;
    power_cdf_.push_back(float(total_power));
  }
  for (float& c : power_cdf_) c = float(double(c) / total_power);
  if (!power_cdf_.empty()) power_cdf_.back() = 1.0f;
  if (groups_.size() <= kWeighedGroups) fill_columns(groups_, columns_);
  for (const Triangle& t : triangles_)
    geometry_.push_back({scene.vertex(t.tri, 0), scene.vertex(t.tri, 1), scene.vertex(t.tri, 2),
                         scene.geometric_normal(t.tri), scene.material(t.tri).ke});
}

float EmitterGroups::power_share(uint32_t g) const {
  return power_cdf_[g] - (g == 0 ? 0.0f : power_cdf_[g - 1]);
}

float EmitterGroups::weight(uint32_t index, Vec3 p, Vec3 n) const {
  const EmitterGroup& g = groups_[index];
  const Vec3 to_center = g.center - p;
  const Vec3 reach = g.half_extent;  // the box's farthest corner along n, above its centre:
  const float highest = dot(to_center, n) + reach.x * std::fabs(n.x) + reach.y * std::fabs(n.y) + reach.z * std::fabs(n.z);
  if (highest <= 0) return 0;  // all of it on or below the tangent plane
  if (g.flat && dot(g.plane_normal, p) <= g.plane_offset) return 0;  // behind a one-sided plane
  const float distance2 = std::max(dot(to_center, to_center), g.radius * g.radius);
  return float(g.power / double(distance2));
}

static_assert(EmitterGroups::kWeighedGroups % 4 == 0, "weigh() writes whole lanes of four");

float EmitterGroups::weigh(Vec3 p, Vec3 n, float* w) const {
  const Columns& c = columns_;
  const F4 px = splat(p.x), py = splat(p.y), pz = splat(p.z), nx = splat(n.x), ny = splat(n.y), nz = splat(n.z);
  const F4 ax = splat(std::fabs(n.x)), ay = splat(std::fabs(n.y)), az = splat(std::fabs(n.z)), zero = splat(0);
  for (size_t i = 0; i < c.cx.size(); i += 4) {  // padded to whole lanes by groups that weigh 0
    const F4 tx = load4(&c.cx[i]) - px, ty = load4(&c.cy[i]) - py, tz = load4(&c.cz[i]) - pz;
    const F4 highest = (tx * nx + ty * ny + tz * nz) + load4(&c.hx[i]) * ax + load4(&c.hy[i]) * ay + load4(&c.hz[i]) * az;
    const auto behind = load4(&c.nx[i]) * px + load4(&c.ny[i]) * py + load4(&c.nz[i]) * pz <= load4(&c.offset[i]);
    const F4 d2 = tx * tx + ty * ty + tz * tz, r2 = load4(&c.radius2[i]);
    const F4 distance2 = d2 < r2 ? r2 : d2;  // std::max(d2, r2)
    const D2 low = load2(&c.power[i]) / D2{double(distance2[0]), double(distance2[1])};
    const D2 high = load2(&c.power[i + 2]) / D2{double(distance2[2]), double(distance2[3])};
    const F4 value{float(low[0]), float(low[1]), float(high[0]), float(high[1])};
    const F4 out = ((highest <= zero) | behind) ? zero : value;
    std::memcpy(w + i, &out, sizeof out);
  }
  float total = 0;  // in group order, as choose() and probability() always added
  for (size_t i = 0; i < groups_.size(); ++i) total += w[i];
  return total;
}

GroupChoice EmitterGroups::choose(Vec3 p, Vec3 n, float pick) const {
  constexpr float kBelowOne = 0x1.fffffep-1f;
  if (groups_.size() > kWeighedGroups) {
    const uint32_t g = uint32_t(std::lower_bound(power_cdf_.begin(), power_cdf_.end(), pick) - power_cdf_.begin());
    const uint32_t chosen = std::min(g, uint32_t(groups_.size() - 1));
    const float lo = chosen == 0 ? 0.0f : power_cdf_[chosen - 1];
    return {chosen, power_share(chosen), std::min((pick - lo) / power_share(chosen), kBelowOne)};
  }
  float weights[kWeighedGroups];
  const float total = weigh(p, n, weights);
  if (!(total > 0)) return {};
  const float target = pick * total;
  float below = 0;
  uint32_t chosen = kNone;
  for (uint32_t i = 0; i < groups_.size(); ++i) {
    if (weights[i] <= 0) continue;
    chosen = i;  // the last positive one takes what rounding leaves above the sum
    if (target < below + weights[i]) break;
    below += weights[i];
  }
  return {chosen, weights[chosen] / total, std::clamp((target - below) / weights[chosen], 0.0f, kBelowOne)};
}

float EmitterGroups::probability(uint32_t g, Vec3 p, Vec3 n) const {
  if (groups_.size() > kWeighedGroups) return power_share(g);
  float weights[kWeighedGroups];
  const float total = weigh(p, n, weights);
  return total > 0 ? weights[g] / total : 0.0f;
}

const EmitterGroups::Triangle& EmitterGroups::triangle_by_power(const EmitterGroup& g, float& u) const {
  const auto begin = triangles_.begin() + g.first, end = begin + g.count;
  const auto found = std::lower_bound(begin, end, u, [](const Triangle& t, float x) { return t.cdf < x; });
  const auto it = found == end ? end - 1 : found;
  const float lo = it == begin ? 0.0f : (it - 1)->cdf;
  u = it->pmf > 0 ? std::clamp((u - lo) / it->pmf, 0.0f, 0x1.fffffep-1f) : 0.0f;
  return *it;
}

}  // namespace icr
