/*
 * test_cache_roundtrip.cpp: --cache-out then --cache-in (cache/cache_file.h), through the
 * icrender command line run in-process (icr::cli::run_command_line).
 *
 * Why these invariants are exact. Camera samples are keyed by (pixel, sample, seed) and not by
 * frame, so a second frame of the same camera shades exactly the points the first did. With one
 * bounce (the default) records exist only at those points, and each of them either found a
 * valid record in frame 1, which is still there, or created one there, which is valid at its
 * own position (error 0). So a frame over the cache of a complete
 * frame of the same camera creates no record. The image of that second frame is not frame 1's
 * (frame 1 shaded early pixels from fewer records, and a fresh record's own irradiance where it
 * created one) but it is a deterministic function of the record set: with one thread the order
 * of work is fixed, and the octree a lookup walks depends only on the records' positions and
 * radii (node placement) and, within a node, on the order of its entries, which saving (records
 * in creation order) and loading (inserting in file order) preserve. The file holds the
 * records' floats bit for bit.
 * Hence, at 96 x 64, 1 spp, 1 thread, with the overture off and (separately) on:
 *  1. `--frames 2 --cache-out A`: frame 2 creates 0 records (the overture's pixel centres,
 *     like the camera samples, are the same points in both frames);
 *  2. `--cache-in A --cache-out B` (one frame, same overture setting): creates 0 records,
 *     holds as many as run 1, and its image equals frame 2's bit for bit; B equals A byte for
 *     byte (save, load, save is a fixed point).
 * Frame 1's image differs from frame 2's, which is why frame 2, not frame 1, is the reference.
 * (Mixing the settings would not be exact: an overture over the cache of a run without one
 * looks up at pixel centres that no camera sample hit, and may create records there. Nor
 * would mixing modes: the deterministic and free overtures sample different pixels; so both
 * runs name the mode, and the check runs in each. In the deterministic mode the same holds at any thread count; one thread keeps the
 * free mode's order of work fixed.)
 * Also: a cache file made for another scene (a moved mesh) is refused, naming the file.
 * Every run here passes --no-neighbour-clamp: neighbour clamping (cache/neighbour_clamp.h) shrinks
 * records after they were made, so a point that found a valid record early in frame 1 may lie
 * outside it by frame 2 (1 of 389 records here), and a loaded record is placed in the octree by
 * its shrunk radius, not the one it was inserted with: the invariants above hold only without it.
 */
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "film/image_io.h"
#include "support.h"

namespace icr {
namespace {

const std::filesystem::path kCornell = test::source_dir() / "scenes" / "cornell.json";

int icrender(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"render", kCornell.string(), "--width", "96", "--height", "64",
                                  "--spp", "1", "--threads", "1", "--quiet", "--no-neighbour-clamp"};
  all.insert(all.end(), args.begin(), args.end());
  return test::run_cli_in_process(all).exit_code;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Bit-for-bit equality of two images, reporting the first difference.
void expect_identical(const Film& a, const Film& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  int differing = 0, first = -1;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    if (std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(Vec3)) != 0) {
      if (first < 0) first = int(i);
      ++differing;
    }
  EXPECT_EQ(differing, 0) << what << ": first at pixel " << first;
}

void check_round_trip(const char* overture, const char* mode) {
  test::TempDir dir;
  const auto d = dir.path();
  const auto s = [&](const char* name) { return (d / name).string(); };

  ASSERT_EQ(icrender({overture, mode, "--frames", "2", "-o", s("frame.exr"), "--cache-out", s("a.icr"), "--stats", s("a.json")}), 0);
  const nlohmann::json a = read_json(d / "a.json");
  ASSERT_EQ(a["frames"].size(), 2u);
  const uint64_t created_1 = a["frames"][0]["records_created"], created_2 = a["frames"][1]["records_created"];
  EXPECT_GT(created_1, 100u);  // a real cache, not a trivial one
  EXPECT_EQ(created_2, 0u) << "the second frame of the same camera";
  EXPECT_EQ(uint64_t(a["records"]), created_1);

  ASSERT_EQ(icrender({overture, mode, "--cache-in", s("a.icr"), "-o", s("loaded.exr"), "--cache-out", s("b.icr"), "--stats",
                      s("b.json")}),
            0);
  const nlohmann::json b = read_json(d / "b.json");
  EXPECT_EQ(uint64_t(b["cache"]["records_created"]), 0u);
  EXPECT_EQ(uint64_t(b["records"]), created_1);
  expect_identical(read_image(d / "loaded.exr"), read_image(d / "frame_0002.exr"), "loaded cache vs second frame");
  EXPECT_EQ(read_bytes(d / "b.icr"), read_bytes(d / "a.icr")) << "save, load, save is not a fixed point";

  // The image really depends on how the cache came about: frame 1 (grown while rendering)
  // differs from frame 2, so comparing with frame 1 would have been wrong.
  const Film f1 = read_image(d / "frame_0001.exr"), f2 = read_image(d / "frame_0002.exr");
  EXPECT_NE(std::memcmp(f1.pixels.data(), f2.pixels.data(), f1.pixels.size() * sizeof(Vec3)), 0);
}

TEST(CacheRoundTrip, LoadedCacheRendersLikeTheSecondFrame) { check_round_trip("--no-overture", "--free"); }

TEST(CacheRoundTrip, LoadedCacheRendersLikeTheSecondFrameWithTheOverture) { check_round_trip("--overture", "--free"); }

TEST(CacheRoundTrip, DeterministicLoadedCacheRendersLikeTheSecondFrame) {
  check_round_trip("--no-overture", "--deterministic");
  check_round_trip("--overture", "--deterministic");
}

TEST(CacheRoundTrip, ACacheFromAnotherSceneIsRefused) {
  test::TempDir dir;
  const auto d = dir.path();
  ASSERT_EQ(icrender({"--no-overture", "--rays-per-record", "16", "-o", (d / "x.exr").string(), "--cache-out",
                      (d / "x.icr").string()}),
            0);
  // Another scene: the Cornell box moved by a transform, so its fingerprint differs.
  const auto scene = dir.write("moved.json", R"({
    "camera": {"eye": [278, 273, -800], "look_at": [278, 273, 0], "up": [0, 1, 0], "fov": 39.3, "width": 96, "height": 64},
    "meshes": [{"file": ")" + (test::source_dir() / "data" / "cornell" / "cornell.obj").string() +
                                                R"(", "transform": {"translate": [1, 0, 0]}}]
  })");
  // Through the executable, to read the message.
  const auto result = test::run_cli("render " + scene.string() + " --quiet --cache-in " + (d / "x.icr").string() +
                                    " -o " + (d / "y.exr").string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("x.icr: the cache was computed for another scene"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(d / "y.exr"));
}

}  // namespace
}  // namespace icr
