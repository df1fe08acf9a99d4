/*
 * octree.cpp: see octree.h for the wait-free protocol.
 */
#include "cache/octree.h"

namespace icr {
namespace {

int octant_of(Vec3 p, Vec3 center) {
  return (p.x > center.x ? 1 : 0) | (p.y > center.y ? 2 : 0) | (p.z > center.z ? 4 : 0);
}

Vec3 child_center(Vec3 center, float half, int octant) {
  const float q = half * 0.5f;
  return {center.x + (octant & 1 ? q : -q), center.y + (octant & 2 ? q : -q), center.z + (octant & 4 ? q : -q)};
}

size_t blocks_for(size_t max_bytes, size_t block_bytes) { return std::max<size_t>(1, max_bytes / block_bytes); }

}  // namespace

NodeBlock::~NodeBlock() {
  for (auto& chunks : chunk)
    for (auto& c : chunks) delete[] c.load(std::memory_order_relaxed);  // destroyed after all threads joined
}

Octree::Octree(Vec3 lo, Vec3 hi, size_t max_bytes, float accuracy)
    // Records take most of the memory; nodes are few (typically one per several records).
    : records_(blocks_for(max_bytes - max_bytes / 4, sizeof(RecordBlock))),
      nodes_(blocks_for(max_bytes / 4, sizeof(NodeBlock))),
      accuracy_(accuracy) {
  root_center_ = (lo + hi) * 0.5f;
  root_half_ = 0.5f * max_component(hi - lo) * 1.01f + 1e-6f;
  root_ = new_node(root_center_, root_half_);
}

uint32_t Octree::new_node(Vec3 center, float half) {
  const uint32_t n = nodes_.allocate();
  place_node(n, center, half);
  return n;
}

void Octree::place_node(uint32_t n, Vec3 center, float half) {
  // Plain stores: the node is private until a release CAS attaches it.
  nodes_.block_of(n).cube[n % NodeBlock::kSize] = {center.x, center.y, center.z, half};
}

uint32_t Octree::insert(const Record& r, OctreeCounters& counters) {
  const float influence = accuracy_ * r.radius;
  const uint32_t index = records_.allocate();
  RecordBlock& rb = records_.block_of(index);
  const size_t i = index % RecordBlock::kSize;
  // Plain stores: no reader can reach slot `i` until append() publishes it with release.
  rb.position[i] = r.position;
  rb.normal[i] = r.normal;
  rb.radius[i] = r.radius;
  rb.level[i] = r.level;
  rb.irradiance[i] = r.irradiance;
  for (int c = 0; c < 3; ++c) {
    rb.rot_grad[i][c] = r.rot_grad[c];
    rb.trans_grad[i][c] = r.trans_grad[c];
  }
  rb.checksum[i] = record_checksum(r);

  uint32_t node = root_;
  uint32_t spare = UINT32_MAX;  // a node built for a lost CAS, reused at the next level
  float half = root_half_;
  Vec3 center = root_center_;
  for (int depth = 0; depth < kMaxDepth && half * 0.5f >= influence; ++depth) {
    const int octant = octant_of(r.position, center);
    std::atomic<uint32_t>& slot = nodes_.block_of(node).child[node % NodeBlock::kSize][octant];
    const Vec3 c_center = child_center(center, half, octant);
    // acquire: pairs with the attaching CAS, so the child's centre and size are visible.
    uint32_t child = slot.load(std::memory_order_acquire);
    if (child == 0) {
      uint32_t fresh;
      if (spare != UINT32_MAX) {
        fresh = spare;
        place_node(fresh, c_center, half * 0.5f);  // a node built for a lost CAS one level up
        spare = UINT32_MAX;
      } else {
        fresh = new_node(c_center, half * 0.5f);
      }
      uint32_t expected = 0;
      // acq_rel: release publishes the fresh node's fields; acquire (also on failure) sees the winner's.
      if (slot.compare_exchange_strong(expected, fresh + 1, std::memory_order_acq_rel, std::memory_order_acquire)) {
        child = fresh + 1;
      } else {
        child = expected;  // descend into the winner's child: the record is not lost
        spare = fresh;
        ++counters.cas_races;
      }
    }
    node = child - 1;
    center = c_center;
    half *= 0.5f;
  }
  append(node, index, r);
  return index;
}

void Octree::append(uint32_t node, uint32_t record_index, const Record& r) {
  NodeBlock& b = nodes_.block_of(node);
  const size_t i = node % NodeBlock::kSize;
  // relaxed: the slot only needs to be unique; readers tolerate reserved, unwritten slots.
  const uint32_t slot = b.count[i].fetch_add(1, std::memory_order_relaxed);
  int k;
  uint32_t offset;
  chunk_of_slot(slot, k, offset);
  if (k >= NodeBlock::kChunks) throw CacheFull("irradiance cache: octree node record list is full");
  // acquire: see the zeroed contents of a chunk another thread installed.
  NodeEntry* chunk = b.chunk[i][k].load(std::memory_order_acquire);
  if (!chunk) {
    const uint32_t size = NodeBlock::kFirstChunk << k;
    auto* fresh = new NodeEntry[size]();
    NodeEntry* expected = nullptr;
    // acq_rel: release publishes our zeroed chunk; acquire on failure sees the winner's.
    if (b.chunk[i][k].compare_exchange_strong(expected, fresh, std::memory_order_acq_rel, std::memory_order_acquire)) {
      chunk = fresh;
      // relaxed: a statistic read after the frame's threads have joined.
      chunk_bytes_.fetch_add(size * sizeof(NodeEntry), std::memory_order_relaxed);
    } else {
      delete[] fresh;
      chunk = expected;
    }
  }
  NodeEntry& entry = chunk[offset];  // this thread's alone: its slot came from the fetch_add
  entry.x = r.position.x;
  entry.y = r.position.y;
  entry.z = r.position.z;
  entry.radius = r.radius;
  // release: publishes the entry's and the record's plain-stored fields to any reader that
  // acquires this id.
  entry.id.store(record_index + 1, std::memory_order_release);
}

bool Octree::interpolate(Vec3 x, Vec3 n, uint32_t level, Vec3& irradiance) const {
  const float accuracy = accuracy_;
  Vec3 sum(0);
  float weight_sum = 0;
  auto consider = [&](const NodeEntry& entry, uint32_t id) {
    // Most candidates lie beyond a * R_i, where the distance term alone reaches the threshold:
    // reject them from the entry, before touching the record, the square roots and the division
    // (the weight there is 0 anyway).
    const Vec3 xi(entry.x, entry.y, entry.z);
    const float radius = entry.radius;
    const Vec3 d = x - xi;
    if (dot(d, d) >= accuracy * accuracy * radius * radius) return;
    const RecordBlock& rb = records_.block_of(id);
    const size_t i = id % RecordBlock::kSize;
    if (rb.level[i] != level) return;
    const Vec3 ni = rb.normal[i];
    const float error = ward_error(x, n, xi, ni, radius);
    if (error >= accuracy || record_in_front(x, n, xi, ni, radius)) return;
    const float w = record_weight(error, accuracy);
    if (!(w > 0)) return;
    sum += extrapolate(x, n, xi, ni, rb.irradiance[i], rb.rot_grad[i], rb.trans_grad[i]) * w;
    weight_sum += w;
  };
  walk([&](uint32_t node) { for_each_entry(node, consider); },
       [&](uint32_t child) {
         const NodeBlock::Cube& cube = node_cube(child);
         const float reach = 2.0f * cube.half;  // the child's cube grown by its half size
         return std::fabs(x.x - cube.cx) <= reach && std::fabs(x.y - cube.cy) <= reach &&
                std::fabs(x.z - cube.cz) <= reach;
       });
  if (!(weight_sum > 0)) return false;
  irradiance = vmax(sum / weight_sum, Vec3(0));
  return true;
}

Record Octree::record(uint32_t id) const {
  const RecordBlock& rb = records_.block_of(id);
  const size_t i = id % RecordBlock::kSize;
  Record r;
  r.position = rb.position[i];
  r.normal = rb.normal[i];
  r.radius = rb.radius[i];
  r.level = rb.level[i];
  r.irradiance = rb.irradiance[i];
  for (int c = 0; c < 3; ++c) {
    r.rot_grad[c] = rb.rot_grad[i][c];
    r.trans_grad[c] = rb.trans_grad[i][c];
  }
  return r;
}

uint64_t Octree::records_reachable() const {
  uint64_t n = 0;
  for_each_record([&](uint32_t) { ++n; });
  return n;
}

size_t Octree::bytes() const {
  // relaxed: read after the frame's threads have joined.
  return records_.bytes() + nodes_.bytes() + chunk_bytes_.load(std::memory_order_relaxed);
}

}  // namespace icr
