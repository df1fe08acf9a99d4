/*
 * octree.cpp: see octree.h for the wait-free protocol.
 */
#include "cache/octree.h"

#include <algorithm>
#include <vector>

namespace icr {

namespace {

// A record's fields but its radius, from a Record into its slot or back: StoredRecord names them
// as Record does. (A published radius may shrink: it is read with current_radius().)
template <class To, class From>
void copy_record_fields(To& to, const From& from) {
  to.position = from.position;
  to.normal = from.normal;
  to.level = from.level;
  to.irradiance = from.irradiance;
  for (int c = 0; c < 3; ++c) {
    to.rot_grad[c] = from.rot_grad[c];
    to.trans_grad[c] = from.trans_grad[c];
  }
}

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
    // Records take most of the memory. Nodes are a quarter: a record is listed in about four,
    // and most nodes are shared by many records (sparse records of tiny radii fill it first).
    : records_(blocks_for(max_bytes - max_bytes / 4, sizeof(RecordBlock))),
      nodes_(blocks_for(max_bytes / 4, sizeof(NodeBlock))),
      accuracy_(accuracy) {
  root_center_ = (lo + hi) * 0.5f;
  root_half_ = 0.5f * max_component(hi - lo) * 1.01f + 1e-6f;
  root_ = nodes_.allocate();
}

uint32_t Octree::insert(const Record& r, OctreeCounters& counters) {
  const uint32_t index = records_.allocate();
  StoredRecord& slot = records_.block_of(index).slot[index % RecordBlock::kSize];
  // Plain stores: no reader can reach the slot until append() publishes it with release.
  copy_record_fields(slot, r);
  slot.radius = r.radius;
  slot.checksum = record_checksum(r);

  const float influence = accuracy_ * r.radius;
  Insertion insertion{r, index, influence, r.position - Vec3(influence), r.position + Vec3(influence), counters};
  insert_below(root_, root_center_, root_half_, 0, true, insertion);
  return index;
}

void Octree::insert_below(uint32_t node, Vec3 center, float half, int depth, bool home, Insertion& ins) {
  if (depth >= kMaxDepth || half * 0.5f < ins.influence) {
    append(node, ins, home);
    return;
  }
  const int home_octant = home ? octant_of(ins.record.position, center) : -1;
  for (int octant = 0; octant < 8; ++octant) {
    // The same half-space rule as octant_of: a coordinate equal to the centre is low.
    const bool overlaps = ((octant & 1) ? ins.hi.x > center.x : ins.lo.x <= center.x) &&
                          ((octant & 2) ? ins.hi.y > center.y : ins.lo.y <= center.y) &&
                          ((octant & 4) ? ins.hi.z > center.z : ins.lo.z <= center.z);
    if (!overlaps) continue;
    const uint32_t child = child_or_attach(node, octant, ins);
    insert_below(child, child_center(center, half, octant), half * 0.5f, depth + 1, octant == home_octant, ins);
  }
}

uint32_t Octree::child_or_attach(uint32_t node, int octant, Insertion& ins) {
  std::atomic<uint32_t>& slot = nodes_.block_of(node).child[node % NodeBlock::kSize][octant];
  // acquire: pairs with the attaching CAS, so whatever the winner wrote before it is visible.
  const uint32_t child = slot.load(std::memory_order_acquire);
  if (child != 0) return child - 1;
  const uint32_t fresh = ins.spare != UINT32_MAX ? ins.spare : nodes_.allocate();
  ins.spare = UINT32_MAX;
  uint32_t expected = 0;
  // acq_rel: release publishes the fresh (zeroed) node; acquire (also on failure) sees the winner's.
  if (slot.compare_exchange_strong(expected, fresh + 1, std::memory_order_acq_rel, std::memory_order_acquire))
    return fresh;
  ins.spare = fresh;  // lost the race: descend into the winner's child, keep ours for later
  ++ins.counters.cas_races;
  return expected - 1;
}

void Octree::append(uint32_t node, const Insertion& ins, bool home) {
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
    const uint32_t size = NodeBlock::chunk_size(uint32_t(k));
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
  entry.x = ins.record.position.x;
  entry.y = ins.record.position.y;
  entry.z = ins.record.position.z;
  entry.radius = ins.record.radius;
  entry.home = home ? 1 : 0;
  // release: publishes the entry's and the record's plain-stored fields to any reader that
  // acquires this id.
  entry.id.store(ins.index + 1, std::memory_order_release);
}

bool Octree::interpolate(Vec3 x, Vec3 n, uint32_t level, Vec3& irradiance) const {
  IrradianceSum sum;
  accumulate(x, n, level, sum);
  if (!sum.found()) return false;
  irradiance = sum.estimate();
  return true;
}

void Octree::accumulate(Vec3 x, Vec3 n, uint32_t level, IrradianceSum& sum) const {
  const float accuracy = accuracy_;
  auto consider = [&](const NodeEntry& entry, uint32_t id) {
    // Most candidates lie beyond a * R_i: reject them from the entry, before touching the
    // record, the square roots and the division.
    const Vec3 xi(entry.x, entry.y, entry.z);
    const float radius = entry.radius;
    if (beyond_reach(x, xi, radius, accuracy)) return;
    const StoredRecord& r = stored(id);
    if (r.level != level) return;
    // The entry's radius is the one inserted; the record's may have shrunk since.
    add_valid_record(x, n, xi, r.normal, current_radius(id), accuracy, r.irradiance, r.rot_grad, r.trans_grad, sum);
  };
  // One path: the nodes that contain x. Every record whose sphere reaches x is listed there.
  uint32_t node = root_;
  Vec3 center = root_center_;
  float half = root_half_;
  for (;;) {
    for_each_entry(node, consider);
    const int octant = octant_of(x, center);
    // acquire: pairs with the attaching CAS, so the child's zeroed lists are visible.
    const uint32_t child = nodes_.block_of(node).child[node % NodeBlock::kSize][octant].load(std::memory_order_acquire);
    if (!child) break;
    node = child - 1;
    center = child_center(center, half, octant);
    half *= 0.5f;
  }
}

void Octree::gather(Vec3 centre, float reach, uint32_t level, CandidateSet& out) const {
  std::vector<uint32_t>& ids = out.gather_scratch();
  collect_in_ball(centre, reach, ids);
  for (uint32_t id : ids)
    if (stored(id).level == level) out.add(record(id));
}

void Octree::clamp_neighbours(Record& r, const RadiusFloor& floor, bool shrink_neighbours) {
  thread_local std::vector<uint32_t> ids;  // scratch, kept to reuse its memory
  collect_in_ball(r.position, r.radius, ids);
  auto neighbour = [&](uint32_t id) {
    const StoredRecord& s = stored(id);
    return s.level == r.level && clamping_neighbours(r.normal, s.normal, accuracy_);
  };
  // The new record's radius first, by every neighbour; then theirs by its final one.
  const float own_floor = floor(r.position);
  for (uint32_t id : ids)
    if (neighbour(id)) r.radius = clamped_radius(r.radius, current_radius(id), length(stored(id).position - r.position), own_floor);
  if (!shrink_neighbours) return;
  for (uint32_t id : ids) {
    if (!neighbour(id)) continue;
    const StoredRecord& s = stored(id);
    const float now = current_radius(id);
    const float clamped = clamped_radius(now, r.radius, length(s.position - r.position), floor(s.position));
    // relaxed: see current_radius(); a racing shrink may win with a larger value (octree.h).
    if (clamped < now) std::atomic_ref<float>(const_cast<float&>(s.radius)).store(clamped, std::memory_order_relaxed);
  }
}

void Octree::collect_in_ball(Vec3 centre, float reach, std::vector<uint32_t>& ids) const {
  // Every node whose cube meets the ball's box: a record whose sphere reaches a point q of the
  // ball is listed in the node of its depth that contains q (insert_below's overlap rule), and
  // every ancestor of that node contains q too. A lookup outside the root cube descends as if
  // from the nearest point inside it (octant_of), so the box is clamped to the root cube.
  const Vec3 root_lo = lo(), root_hi = hi();
  const Vec3 box_lo = vmin(vmax(centre - Vec3(reach), root_lo), root_hi);
  const Vec3 box_hi = vmin(vmax(centre + Vec3(reach), root_lo), root_hi);
  const float accuracy = accuracy_;
  ids.clear();
  // Plain floats, not Vec3: Vec3's default member initializers would zero the whole stack on
  // every gather (6.5 KB, a large share of the gather's time).
  struct Visit {
    uint32_t node;
    float x, y, z, half;
    Vec3 center() const { return {x, y, z}; }
  };
  Visit stack[8 * (kMaxDepth + 1)];  // 7 siblings per level plus one: it never fills
  int top = 0;
  stack[top++] = {root_, root_center_.x, root_center_.y, root_center_.z, root_half_};
  while (top > 0) {
    const Visit v = stack[--top];
    for_each_entry(v.node, [&](const NodeEntry& entry, uint32_t id) {
      const Vec3 d = centre - Vec3(entry.x, entry.y, entry.z);
      const float limit = accuracy * entry.radius + reach;
      if (dot(d, d) >= limit * limit) return;
      // The level is tested after the walk: the record's lines are fetched meanwhile.
      const char* lines = reinterpret_cast<const char*>(&stored(id));
      __builtin_prefetch(lines);
      __builtin_prefetch(lines + 64);
      ids.push_back(id);
    });
    const NodeBlock& b = nodes_.block_of(v.node);
    for (int octant = 0; octant < 8; ++octant) {
      // acquire: pairs with the attaching CAS, so the child's zeroed lists are visible.
      const uint32_t child = b.child[v.node % NodeBlock::kSize][octant].load(std::memory_order_acquire);
      if (!child) continue;
      const Vec3 c = child_center(v.center(), v.half, octant);
      const float h = v.half * 0.5f;
      const bool meets = box_lo.x <= c.x + h && box_hi.x >= c.x - h && box_lo.y <= c.y + h && box_hi.y >= c.y - h &&
                         box_lo.z <= c.z + h && box_hi.z >= c.z - h;
      if (meets) stack[top++] = {child - 1, c.x, c.y, c.z, h};
    }
  }
  // A record is listed in up to 8 nodes of its depth; the ball may meet several of them.
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

Record Octree::record(uint32_t id) const {
  const StoredRecord& stored_record = stored(id);
  Record r;
  copy_record_fields(r, stored_record);
  r.radius = current_radius(id);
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
