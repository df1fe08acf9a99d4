/*
 * octree.h: the irradiance-cache octree that every access variant shares.
 *
 * Records live in a pool cut into fixed-size blocks, each record in two cache lines of its own
 * (a lookup that accepts a record reads all of it); octree nodes live in a structure-of-arrays
 * second block pool (centre, half size, eight atomic child indices, an append-only list of
 * entries in geometrically growing chunks). An entry is a record's index with a copy of its
 * position and radius beside it, so a lookup rejects the many distant candidates of a node
 * while reading only that node's contiguous list. Both pools grow by installing a block with
 * one CAS in a fixed directory, so growing never moves anything a reader holds.
 *
 * Placement (Ward's octree, stored the way pbrt stores it): a record whose influence sphere
 * has radius r (= a * R_i) is listed in every node of one depth that its sphere's bounding
 * box overlaps: the deepest depth whose nodes' half size is at least r (so 1 to 8 nodes; one
 * level deeper lists it in up to 27, which tests fewer entries per lookup but takes about three
 * times the memory). A lookup then needs only the one path of nodes that contain the
 * point: every record whose sphere reaches the point is listed on that path exactly once. One of a record's entries, the
 * one on the path of its own position, is its home: walks over all records use home entries.
 *
 * Wait-free protocol (no loop retries, a bounded number of atomic steps per node):
 *  - slot: fetch_add on a counter (XADD);
 *  - child attachment: CAS on the parent's child index; a loser descends into the winner's
 *    child and inserts there, so no computed record is ever lost;
 *  - publication: a record's fields (and its entry's copy of position and radius) are plain
 *    stores, then a release store of its index into the entry; readers acquire-load the index,
 *    skip entries still holding 0, and only then read the rest.
 * The memory cap (max_bytes) bounds both directories; exceeding it throws CacheFull.
 *
 * Radii after publication: neighbour clamping (neighbour_clamp.h) may shrink a published
 * record's radius, never raise it. The record's radius is then read and written as a relaxed
 * std::atomic_ref (any value a reader sees is a valid radius: the inserted one or a clamped
 * one); a shrink is a load and a store, no retry, so two threads shrinking one record at once
 * may leave the larger of their two values (free mode only: deterministic passes publish from
 * one thread). Entries keep the radius as inserted, an upper bound, for their distance pretests;
 * every full validity test reads the record's current radius. The checksum covers the record
 * as inserted.
 *
 * The octree owns Ward's accuracy a: it decides both where a record goes and which records
 * a lookup accepts.
 */
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "cache/candidates.h"
#include "cache/neighbour_clamp.h"
#include "cache/record.h"
#include "cache/weights.h"

namespace icr {

struct CacheFull : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A fixed directory of lazily installed blocks; slot i lives in block i / Block::kSize.
template <class Block>
class BlockPool {
 public:
  explicit BlockPool(size_t max_blocks) : max_blocks_(max_blocks), blocks_(new std::atomic<Block*>[max_blocks]) {
    for (size_t i = 0; i < max_blocks_; ++i) blocks_[i].store(nullptr, std::memory_order_relaxed);  // before sharing
  }
  ~BlockPool() {
    for (size_t i = 0; i < max_blocks_; ++i) delete blocks_[i].load(std::memory_order_relaxed);  // after all threads joined
  }
  BlockPool(const BlockPool&) = delete;
  BlockPool& operator=(const BlockPool&) = delete;

  // Reserves a fresh slot (XADD) and makes sure its block exists.
  uint32_t allocate() {
    // relaxed: uniqueness of the slot needs only atomicity; contents are published elsewhere.
    const uint64_t slot = next_.fetch_add(1, std::memory_order_relaxed);
    if (slot / Block::kSize >= max_blocks_) throw CacheFull("irradiance cache memory cap reached");
    install(size_t(slot / Block::kSize));
    return uint32_t(slot);
  }
  Block& block_of(uint32_t slot) const {
    // acquire: pairs with the release in install(), so the block's zeroed contents are visible.
    return *blocks_[slot / Block::kSize].load(std::memory_order_acquire);
  }
  uint64_t reserved() const {
    // relaxed: a statistic; callers that need a consistent view read after joining threads.
    return std::min<uint64_t>(next_.load(std::memory_order_relaxed), max_blocks_ * Block::kSize);
  }
  size_t bytes() const {
    size_t n = 0;
    for (size_t i = 0; i < max_blocks_; ++i)
      if (blocks_[i].load(std::memory_order_acquire)) n += sizeof(Block);  // acquire: see installed blocks
    return n + max_blocks_ * sizeof(std::atomic<Block*>);
  }

 private:
  void install(size_t index) {
    // acquire: if another thread installed the block, see its construction.
    if (blocks_[index].load(std::memory_order_acquire)) return;
    auto* fresh = new Block();
    Block* expected = nullptr;
    // acq_rel: release publishes our zeroed block; acquire on failure sees the winner's.
    if (!blocks_[index].compare_exchange_strong(expected, fresh, std::memory_order_acq_rel, std::memory_order_acquire))
      delete fresh;  // the winner's block serves
  }

  std::atomic<uint64_t> next_{0};
  size_t max_blocks_;
  std::unique_ptr<std::atomic<Block*>[]> blocks_;
};

// A record in the pool: the fields of a record, with its checksum, in two cache lines. A lookup
// or gather that gets past an entry's distance test reads every field, so one record's fields
// sit together: one array per field would spread a record over seven cache lines, all missed
// at that point.
struct alignas(64) StoredRecord {
  uint32_t level;
  Vec3 normal;
  Vec3 position;
  float radius;
  Vec3 irradiance;
  Vec3 rot_grad[3];
  Vec3 trans_grad[3];
  uint32_t checksum;
};
static_assert(sizeof(StoredRecord) == 128, "a stored record is two cache lines");

struct RecordBlock {
  static constexpr size_t kSize = 2048;
  StoredRecord slot[kSize];
};

// One record in a node's list. `id` (record index + 1; 0 = reserved, not yet written) is
// stored last, with release; the other fields are plain and belong to the appending thread
// until then.
struct NodeEntry {
  float x = 0, y = 0, z = 0, radius = 0;
  std::atomic<uint32_t> id{0};
  uint32_t home = 0;  // 1 on the entry in the node that holds the record's own position
};

struct NodeBlock {
  static constexpr size_t kSize = 1024;
  // Chunk k holds kFirstChunk * 4^k entries: 12 chunks list 22 million records per node, in
  // 96 bytes of pointers (most nodes list a few records: the pointers are most of a node).
  static constexpr int kChunks = 12;
  static constexpr uint32_t kFirstChunk = 4;
  static constexpr uint32_t chunk_size(uint32_t k) { return kFirstChunk << (2 * k); }
  std::atomic<uint32_t> child[kSize][8];      // node index + 1; 0 = none
  std::atomic<uint32_t> count[kSize];         // record slots reserved in this node
  std::atomic<NodeEntry*> chunk[kSize][kChunks];
  ~NodeBlock();
};

struct OctreeCounters {
  uint64_t cas_races = 0;  // child attachments lost to another thread (the record still goes in)
};

class Octree {
 public:
  static constexpr int kMaxDepth = 40;

  // bounds: the region records may occupy (the scene's bounds); max_bytes: the memory cap;
  // accuracy: Ward's a (> 0).
  Octree(Vec3 lo, Vec3 hi, size_t max_bytes, float accuracy);

  // Stores a record (influence radius a * record.radius). Wait-free. Returns the record's
  // index. Throws CacheFull at the memory cap.
  uint32_t insert(const Record& record, OctreeCounters& counters);

  // Gradient-corrected weighted average of the valid records at (x, n) of the given bounce
  // level. Returns false when no record is valid (a cache miss).
  bool interpolate(Vec3 x, Vec3 n, uint32_t level, Vec3& irradiance) const;
  // The same lookup's weighted sum, added to `sum` (in the octree's fixed listing order).
  void accumulate(Vec3 x, Vec3 n, uint32_t level, IrradianceSum& sum) const;
  // Adds to `out`'s current tier every published record of `level` whose sphere of validity
  // reaches the ball (centre, reach), once each, in index order (candidates.h).
  void gather(Vec3 centre, float reach, uint32_t level, CandidateSet& out) const;
  // Neighbour clamping (neighbour_clamp.h) of a record about to be inserted: its radius by
  // every neighbour's here, and where shrink_neighbours, theirs by its (in index order).
  void clamp_neighbours(Record& record, const RadiusFloor& floor, bool shrink_neighbours);

  // Calls f(index) for every published record (for merges, saving and checks).
  template <class F>
  void for_each_record(F&& f) const;

  Record record(uint32_t index) const;
  uint32_t stored_checksum(uint32_t index) const { return stored(index).checksum; }
  uint64_t records_reserved() const { return records_.reserved(); }
  uint64_t records_reachable() const;  // published indices in nodes: equals records_reserved() when none is lost
  size_t bytes() const;
  Vec3 lo() const { return root_center_ - Vec3(root_half_); }
  Vec3 hi() const { return root_center_ + Vec3(root_half_); }
  float accuracy() const { return accuracy_; }

 private:
  // One insert's state while it descends: the record, its sphere's bounding box, and a node
  // built for a lost CAS, kept for the next attachment.
  struct Insertion {
    const Record& record;
    uint32_t index;
    float influence;
    Vec3 lo, hi;
    OctreeCounters& counters;
    uint32_t spare = UINT32_MAX;
  };
  void insert_below(uint32_t node, Vec3 center, float half, int depth, bool home, Insertion& insertion);
  // The child of `node` in `octant`, attached now (CAS) unless another thread did first.
  uint32_t child_or_attach(uint32_t node, int octant, Insertion& insertion);
  void append(uint32_t node, const Insertion& insertion, bool home);
  // Depth first over attached nodes: visit(node) for each. The stack holds 7 siblings per
  // level plus one: it never fills.
  template <class Visit>
  void walk(Visit&& visit) const;
  // f(entry, record index) for each published entry of the node.
  template <class F>
  void for_each_entry(uint32_t node, F&& f) const;

  const StoredRecord& stored(uint32_t index) const { return records_.block_of(index).slot[index % RecordBlock::kSize]; }
  // The record's radius now (see "Radii after publication" above).
  float current_radius(uint32_t index) const {
    // relaxed: a radius is one float that only shrinks; any value read is a valid radius, and
    // the record's other fields were published by the entry's release (nothing else to order).
    return std::atomic_ref<float>(const_cast<float&>(stored(index).radius)).load(std::memory_order_relaxed);
  }
  // The published records whose sphere of validity meets the ball (centre, reach), sorted,
  // once each, into `ids` (every level).
  void collect_in_ball(Vec3 centre, float reach, std::vector<uint32_t>& ids) const;

  BlockPool<RecordBlock> records_;
  BlockPool<NodeBlock> nodes_;
  std::atomic<size_t> chunk_bytes_{0};
  Vec3 root_center_;
  float root_half_ = 1;
  float accuracy_;
  uint32_t root_ = 0;
};

// Chunk k of a node's list covers slots from base(k) = 4 (4^k - 1) / 3 (kFirstChunk = 4), so
// the chunk of `slot` is the largest k with 4^(k+1) <= 3 slot + 4.
inline void chunk_of_slot(uint32_t slot, int& chunk, uint32_t& offset) {
  static_assert(NodeBlock::kFirstChunk == 4, "the formula below assumes chunks of 4 * 4^k");
  const uint64_t scaled = 3 * uint64_t(slot) + 4;
  chunk = (63 - __builtin_clzll(scaled)) / 2 - 1;
  offset = slot - uint32_t(4 * ((uint64_t(1) << (2 * chunk)) - 1) / 3);
}

template <class F>
void Octree::for_each_entry(uint32_t node, F&& f) const {
  const NodeBlock& b = nodes_.block_of(node);
  const size_t i = node % NodeBlock::kSize;
  // relaxed: entries beyond what is published read as 0 below and are skipped anyway.
  const uint32_t count = b.count[i].load(std::memory_order_relaxed);
  for (uint32_t base = 0, k = 0; base < count && k < uint32_t(NodeBlock::kChunks); ++k) {
    const uint32_t size = NodeBlock::chunk_size(k);
    // acquire: pairs with the chunk's installing CAS, so its zeroed entries are visible.
    const NodeEntry* chunk = b.chunk[i][k].load(std::memory_order_acquire);
    if (chunk) {
      const uint32_t end = std::min(size, count - base);
      for (uint32_t s = 0; s < end; ++s) {
        // acquire: pairs with append()'s release, so the entry and its record are fully written.
        const uint32_t id = chunk[s].id.load(std::memory_order_acquire);
        if (id) f(chunk[s], id - 1);  // 0: reserved, not yet written
      }
    }
    base += size;
  }
}

template <class Visit>
void Octree::walk(Visit&& visit) const {
  uint32_t stack[8 * (kMaxDepth + 1)];
  int top = 0;
  stack[top++] = root_;
  while (top > 0) {
    const uint32_t node = stack[--top];
    visit(node);
    const NodeBlock& b = nodes_.block_of(node);
    for (int c = 0; c < 8; ++c) {
      // acquire: pairs with the attaching CAS, so the child's centre and size are visible.
      const uint32_t child = b.child[node % NodeBlock::kSize][c].load(std::memory_order_acquire);
      if (child) stack[top++] = child - 1;
    }
  }
}

template <class F>
void Octree::for_each_record(F&& f) const {
  walk([&](uint32_t node) {
    for_each_entry(node, [&f](const NodeEntry& entry, uint32_t id) {
      if (entry.home) f(id);
    });
  });
}

}  // namespace icr
