/*
 * test_octree.cpp: the octree finds exactly the records a brute-force scan finds. Random
 * records of widely varying radii (so they land at many depths, many listed in several
 * nodes) go into one Octree; at random points, Octree::interpolate must agree with a scan
 * over every record that applies the same validity rule (valid_weight): the same hit or miss,
 * and the same weighted average up to float summation order. A walk over all records must
 * see each record exactly once (its home entry), however many nodes list it. Neighbour
 * clamping shrinks radii both ways, within its floor, and lookups see the shrunk radii.
 */
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "cache/octree.h"
#include "core/rng.h"

namespace icr {
namespace {

Record random_record(Rng& rng, uint32_t level) {
  Record r;
  r.position = Vec3(rng.uniform(), rng.uniform(), rng.uniform());
  r.normal = normalize(Vec3(rng.uniform() - 0.5f, 1.0f, rng.uniform() - 0.5f));
  r.irradiance = Vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 4.0f;
  r.radius = 0.002f + 0.3f * std::pow(rng.uniform(), 3.0f);  // mostly small, some large
  for (int c = 0; c < 3; ++c) {
    r.rot_grad[c] = Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
    r.trans_grad[c] = Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
  }
  r.level = level;
  return r;
}

// `count` random records of bounce levels 0 and 1 alternately, inserted into `tree`.
std::vector<Record> insert_random_records(Octree& tree, Rng& rng, int count) {
  OctreeCounters counters;
  std::vector<Record> records;
  for (int i = 0; i < count; ++i) {
    records.push_back(random_record(rng, uint32_t(i % 2)));
    tree.insert(records.back(), counters);
  }
  return records;
}

// The same estimate as Octree::interpolate, over every record.
bool brute_force(const std::vector<Record>& records, Vec3 x, Vec3 n, uint32_t level, float accuracy, Vec3& e) {
  Vec3 sum(0);
  float weight_sum = 0;
  for (const Record& r : records) {
    if (r.level != level) continue;
    const float w = valid_weight(x, n, r.position, r.normal, r.radius, accuracy);
    if (w == 0) continue;
    sum += extrapolate(x, n, r.position, r.normal, r.irradiance, r.rot_grad, r.trans_grad) * w;
    weight_sum += w;
  }
  if (!(weight_sum > 0)) return false;
  e = vmax(sum / weight_sum, Vec3(0));
  return true;
}

TEST(Octree, LookupsFindWhatABruteForceScanFinds) {
  const float accuracy = 0.3f;
  Octree tree(Vec3(0), Vec3(1), size_t(256) << 20, accuracy);
  Rng rng(11, 5);
  const std::vector<Record> records = insert_random_records(tree, rng, 4000);
  int hits = 0;
  for (int q = 0; q < 20000; ++q) {
    // Points near records (so that most queries hit) and anywhere (including outside the box).
    const Record& near = records[size_t(rng.uniform() * float(records.size())) % records.size()];
    const Vec3 jitter = Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
    const Vec3 x = q % 3 == 0 ? jitter * 1.2f + Vec3(0.5f) : near.position + jitter * (near.radius * 0.3f);
    const Vec3 n = q % 5 == 0 ? normalize(Vec3(rng.uniform(), rng.uniform(), rng.uniform()) + Vec3(0.01f)) : near.normal;
    const uint32_t level = q % 7 == 0 ? 1 - near.level : near.level;
    Vec3 expected, found;
    const bool expect_hit = brute_force(records, x, n, level, accuracy, expected);
    ASSERT_EQ(tree.interpolate(x, n, level, found), expect_hit) << "query " << q;
    if (!expect_hit) continue;
    ++hits;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(found[c], expected[c], 1e-4f * (1 + std::fabs(expected[c]))) << "query " << q;
  }
  EXPECT_GT(hits, 5000) << "the queries should mostly hit";
}

// A candidate set gathered for a ball answers every lookup inside the ball as the octree does:
// the same hit or miss, and the same estimate up to summation order (candidates.h).
TEST(Octree, GatheredCandidatesAnswerAsTheOctreeDoes) {
  const float accuracy = 0.3f;
  Octree tree(Vec3(0), Vec3(1), size_t(256) << 20, accuracy);
  Rng rng(17, 3);
  const std::vector<Record> records = insert_random_records(tree, rng, 4000);
  CandidateSet set;
  int hits = 0, misses = 0, answered = 0;
  for (int b = 0; b < 2000; ++b) {
    const Record& near = records[size_t(rng.uniform() * float(records.size())) % records.size()];
    // Balls of a pixel's size and up to several records' reach, most around a record's centre.
    const Vec3 centre = near.position + Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f) *
                                            (b % 4 == 0 ? near.radius : 0.2f * near.radius);
    const float reach = (b % 8 == 0 ? 0.05f : 0.1f * near.radius) * std::pow(rng.uniform(), 2.0f);
    const uint32_t level = near.level;
    set.reset(centre, reach, level, accuracy);
    tree.gather(centre, reach, level, set);
    set.end_tier();
    std::set<size_t> distinct;
    for (int q = 0; q < 10; ++q) {
      // Points anywhere in the ball, its surface included (the farthest a set may serve).
      Vec3 offset = Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
      offset = length(offset) > 0 ? normalize(offset) * (q == 0 ? reach : reach * rng.uniform()) : Vec3(0);
      const Vec3 x = centre + offset;
      if (!set.covers(x, level)) continue;  // rounding at the surface
      ++answered;
      const Vec3 n = q % 4 == 0 ? normalize(Vec3(rng.uniform(), rng.uniform(), rng.uniform()) + Vec3(0.01f)) : near.normal;
      Vec3 expected, found;
      const bool expect_hit = tree.interpolate(x, n, level, expected);
      ASSERT_EQ(set.interpolate(x, n, found), expect_hit) << "ball " << b << " query " << q;
      if (!expect_hit) {
        ++misses;
        continue;
      }
      ++hits;
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(found[c], expected[c], 1e-4f * (1 + std::fabs(expected[c]))) << "ball " << b;
    }
  }
  EXPECT_GT(answered, 15000);
  EXPECT_GT(hits, 5000) << "the queries should mostly hit";
  EXPECT_GT(misses, 50) << "some queries should miss (the test must see both answers)";
}

// The set lists each record once, although a record is listed in up to 8 nodes of its depth.
TEST(Octree, AGatherListsEachRecordOnce) {
  Octree tree(Vec3(0), Vec3(1), size_t(64) << 20, 0.5f);
  OctreeCounters counters;
  Record r;
  r.position = Vec3(0.5f);  // on the centre of the root: its sphere meets all eight octants
  r.normal = Vec3(0, 1, 0);
  r.radius = 0.2f;
  tree.insert(r, counters);
  CandidateSet set;
  set.reset(Vec3(0.5f), 0.3f, 0, 0.5f);
  tree.gather(Vec3(0.5f), 0.3f, 0, set);
  set.end_tier();
  EXPECT_EQ(set.size(), 1u);
  set.reset(Vec3(0.5f), 0.3f, 1, 0.5f);
  tree.gather(Vec3(0.5f), 0.3f, 1, set);  // another bounce level: none
  EXPECT_EQ(set.size(), 0u);
}

TEST(Octree, AWalkSeesEveryRecordOnce) {
  Octree tree(Vec3(0), Vec3(1), size_t(64) << 20, 0.25f);
  OctreeCounters counters;
  Rng rng(3, 9);
  for (int i = 0; i < 3000; ++i) tree.insert(random_record(rng, 0), counters);
  std::multiset<uint32_t> seen;
  tree.for_each_record([&](uint32_t id) { seen.insert(id); });
  ASSERT_EQ(seen.size(), 3000u);
  for (uint32_t id = 0; id < 3000; ++id) EXPECT_EQ(seen.count(id), 1u) << "record " << id;
  EXPECT_EQ(tree.records_reachable(), tree.records_reserved());
}

}  // namespace
}  // namespace icr

namespace icr {
namespace {

// Node lists grow in chunks of 4 * 4^k entries; every slot maps to one chunk and offset, in order.
TEST(Octree, SlotsMapToConsecutiveChunkPositions) {
  int chunk = -1;
  uint32_t offset = 0, expected_chunk = 0, expected_offset = 0;
  for (uint32_t slot = 0; slot < 2000000; ++slot) {
    chunk_of_slot(slot, chunk, offset);
    ASSERT_EQ(uint32_t(chunk), expected_chunk) << "slot " << slot;
    ASSERT_EQ(offset, expected_offset) << "slot " << slot;
    if (++expected_offset == NodeBlock::chunk_size(expected_chunk)) {
      ++expected_chunk;
      expected_offset = 0;
    }
  }
  chunk_of_slot(4 * ((1u << 24) - 1) / 3, chunk, offset);  // the first slot past 12 chunks
  EXPECT_EQ(chunk, NodeBlock::kChunks);
  EXPECT_EQ(offset, 0u);
}

// Neighbour clamping (neighbour_clamp.h): a large record inserted first shrinks to a small
// neighbour's radius plus their distance when the small one is inserted clamped; a large one
// inserted after a small one is clamped itself; neither goes below the floor; records facing
// away or of another bounce level are left alone; lookups and gathers use the shrunk radius.
Record flat_record(Vec3 position, float radius, Vec3 normal = Vec3(0, 1, 0), uint32_t level = 0) {
  Record r;
  r.position = position;
  r.normal = normal;
  r.irradiance = Vec3(1);
  r.radius = radius;
  r.level = level;
  return r;
}

TEST(Octree, NeighbourClampingShrinksBothWays) {
  const float accuracy = 0.4f;
  const RadiusFloor no_floor = [](Vec3) { return 0.0f; };
  Octree tree(Vec3(0), Vec3(1), size_t(64) << 20, accuracy);
  OctreeCounters counters;
  Record big = flat_record(Vec3(0.2f, 0.5f, 0.5f), 0.5f);
  tree.clamp_neighbours(big, no_floor, true);
  EXPECT_EQ(big.radius, 0.5f) << "nothing to clamp against";
  const uint32_t big_id = tree.insert(big, counters);
  // Before the small record: (0.2 + 0.4 * 0.5 - 0.01) is within the big record's reach.
  const Vec3 probe(0.39f, 0.5f, 0.5f);
  Vec3 e;
  ASSERT_TRUE(tree.interpolate(probe, Vec3(0, 1, 0), 0, e));
  Record small = flat_record(Vec3(0.4f, 0.5f, 0.5f), 0.01f);
  tree.clamp_neighbours(small, no_floor, true);
  EXPECT_EQ(small.radius, 0.01f);
  tree.insert(small, counters);
  EXPECT_NEAR(tree.record(big_id).radius, 0.01f + 0.2f, 1e-6f) << "R_big <= R_small + d";
  // Now the big record reaches 0.4 * 0.21 = 0.084 only, and the small one 0.004.
  EXPECT_FALSE(tree.interpolate(probe, Vec3(0, 1, 0), 0, e)) << "the lookup must use the shrunk radius";
  CandidateSet set;
  set.reset(probe, 0.001f, 0, accuracy);
  tree.gather(probe, 0.001f, 0, set);
  set.end_tier();
  EXPECT_FALSE(set.interpolate(probe, Vec3(0, 1, 0), e)) << "gathered copies carry the shrunk radius";

  // A large record after a small one is clamped itself; one facing away or of another level is not.
  Record late = flat_record(Vec3(0.7f, 0.5f, 0.5f), 0.5f);
  tree.clamp_neighbours(late, no_floor, true);
  EXPECT_NEAR(late.radius, 0.01f + 0.3f, 1e-6f);
  Record facing = flat_record(Vec3(0.7f, 0.5f, 0.5f), 0.5f, Vec3(1, 0, 0));
  tree.clamp_neighbours(facing, no_floor, true);
  EXPECT_EQ(facing.radius, 0.5f);
  Record deeper = flat_record(Vec3(0.7f, 0.5f, 0.5f), 0.5f, Vec3(0, 1, 0), 1);
  tree.clamp_neighbours(deeper, no_floor, true);
  EXPECT_EQ(deeper.radius, 0.5f);

  // The floor: neither radius goes below it (nor above its own).
  const RadiusFloor floor = [](Vec3) { return 0.35f; };
  Record floored = flat_record(Vec3(0.7f, 0.5f, 0.5f), 0.5f);
  tree.clamp_neighbours(floored, floor, false);
  EXPECT_EQ(floored.radius, 0.35f);
  EXPECT_NEAR(tree.record(big_id).radius, 0.21f, 1e-6f) << "shrink_neighbours false leaves them";
  Record tiny = flat_record(Vec3(0.25f, 0.5f, 0.5f), 0.001f);
  tree.clamp_neighbours(tiny, floor, true);
  EXPECT_NEAR(tree.record(big_id).radius, 0.21f, 1e-6f) << "0.21 is below the floor: kept";
  EXPECT_EQ(tiny.radius, 0.001f) << "the floor never raises a radius";
}

}  // namespace
}  // namespace icr
