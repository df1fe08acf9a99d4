/*
 * test_determinism.cpp: deterministic renders (RenderOptions::deterministic, --deterministic)
 * give bit-identical results whatever the thread count, the cache variant and the run.
 *  - The Cornell box and a textured scene (written here: a checker-textured floor and wall
 *    under a quad light): the pixels, the cache's records (in index order, every field) and
 *    the --cache-out bytes are exactly those of the single-threaded WF render, at 1, 2, 3 and
 *    8 threads, for WF, LCK, LW and TRA (1 thread: it refuses more), and in a second run.
 *  - Two bounces (the deeper records grow a tile's records during its own records' gathers):
 *    identical at 1 and 3 threads, WF and LW.
 *  - A 5-frame orbit, the cache living on between frames: each frame's pixels and records
 *    identical at 1 and 2 threads.
 *  - The renders really use the deterministic passes: the free mode at 2 threads computes
 *    records in another order, so its saved cache differs from the deterministic one.
 *  - --stats says "deterministic": true or false; without --deterministic every render is free.
 * Tiny images (80x60, one camera sample, 64 hemisphere rays) keep the whole file near a second.
 */
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "cache/cache_file.h"
#include "cli_support.h"
#include "film/image_io.h"
#include "render/animation.h"
#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

struct Result {
  decltype(Film::pixels) pixels;
  std::vector<Record> records;  // index order
  std::vector<char> cache_file;
};

void shrink(SceneDesc& desc) {
  desc.camera.width = 80;
  desc.camera.height = 60;
  desc.render.spp = 1;
  desc.render.rays_per_record = 64;
}

SceneDesc cornell() {
  SceneDesc desc = test::load_desc(test::source_dir() / "scenes" / "cornell.json");
  shrink(desc);
  return desc;
}

// A floor and a back wall with an 8x8 checker texture (PNG: the image module decodes it),
// lit by a quad light; the camera looks at the corner between them.
class TexturedScene {
 public:
  TexturedScene() {
    Film checker(8, 8);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) checker.at(x, y) = ((x + y) & 1) ? Vec3(0.9f, 0.2f, 0.1f) : Vec3(0.1f, 0.6f, 0.9f);
    write_image(dir_.path() / "checker.png", checker);
    dir_.write("room.mtl", "newmtl checker\nKd 1 1 1\nmap_Kd checker.png\n");
    dir_.write("room.obj",
               "mtllib room.mtl\nusemtl checker\n"
               "v -2 0 -2\nv 2 0 -2\nv 2 0 2\nv -2 0 2\nv -2 3 -2\nv 2 3 -2\n"
               "vt 0 0\nvt 3 0\nvt 3 3\nvt 0 3\n"
               "f 1/1 4/4 3/3\nf 1/1 3/3 2/2\nf 1/1 2/2 6/3\nf 1/1 6/3 5/4\n");
    dir_.write("scene.json",
               R"({"camera": {"eye": [0.5, 1.5, 3.5], "look_at": [0, 0.8, -2], "fov": 50, "width": 80, "height": 60},
                   "meshes": [{"file": "room.obj"}],
                   "quad_lights": [{"corner": [-0.5, 2.5, -0.5], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "radiance": [8, 8, 8]}]})");
  }
  SceneDesc desc() const {
    SceneDesc d = test::load_desc(dir_.path() / "scene.json");
    shrink(d);
    return d;
  }

 private:
  test::TempDir dir_;
};

std::vector<Record> records_of(const Octree& tree) {
  std::vector<Record> records(tree.records_reserved());
  for (uint32_t i = 0; i < records.size(); ++i) records[i] = tree.record(i);
  return records;
}

std::vector<char> saved_cache(const Octree& tree, const Scene& scene) {
  test::TempDir dir;
  const auto path = dir.path() / "cache.bin";
  save_cache(path, tree, scene_fingerprint(scene));
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

RenderOptions options(CacheVariant variant, int threads, bool deterministic = true) {
  RenderOptions o;
  o.cache = variant;
  o.threads = threads;
  o.deterministic = deterministic;
  return o;
}

Result render(const SceneDesc& desc, const RenderOptions& o) {
  const Scene scene = load_scene(desc);
  Renderer renderer(scene, desc, o);
  RenderStats stats;
  const Film film = renderer.render_frame(stats);
  EXPECT_EQ(stats.deterministic, o.deterministic);
  return {film.pixels, records_of(renderer.cache()->global()), saved_cache(renderer.cache()->global(), scene)};
}

// Bitwise: -0 and 0 differ, a NaN equals itself.
bool same_bits(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

void expect_identical(const Result& got, const Result& want, const std::string& what) {
  ASSERT_EQ(got.pixels.size(), want.pixels.size()) << what;
  size_t differing = 0;
  for (size_t i = 0; i < got.pixels.size(); ++i) differing += !same_bits(&got.pixels[i], &want.pixels[i], sizeof(Vec3));
  EXPECT_EQ(differing, 0u) << what << ": pixels differ";
  ASSERT_EQ(got.records.size(), want.records.size()) << what << ": record counts differ";
  size_t records_differing = 0;
  for (size_t i = 0; i < got.records.size(); ++i) {
    const Record &a = got.records[i], &b = want.records[i];
    records_differing += !(record_checksum(a) == record_checksum(b) && same_bits(&a.position, &b.position, sizeof(Vec3)) &&
                           same_bits(&a.irradiance, &b.irradiance, sizeof(Vec3)) && a.radius == b.radius &&
                           same_bits(a.trans_grad, b.trans_grad, sizeof a.trans_grad) &&
                           same_bits(a.rot_grad, b.rot_grad, sizeof a.rot_grad) && a.level == b.level);
  }
  EXPECT_EQ(records_differing, 0u) << what << ": records differ";
  EXPECT_TRUE(got.cache_file == want.cache_file) << what << ": cache files differ";
}

// Every variant and thread count, and a second run, against the single-threaded WF render.
void expect_independent_of_threads_and_variant(const SceneDesc& desc) {
  const Result reference = render(desc, options(CacheVariant::wf, 1));
  ASSERT_GT(reference.records.size(), 20u) << "the scene should need records";
  expect_identical(render(desc, options(CacheVariant::tra, 1)), reference, "tra 1 thread");
  for (int threads : {1, 2, 3, 8})
    for (CacheVariant v : {CacheVariant::wf, CacheVariant::lck, CacheVariant::lw})
      expect_identical(render(desc, options(v, threads)), reference,
                       std::string(variant_name(v)) + " at " + std::to_string(threads) + " threads");
  expect_identical(render(desc, options(CacheVariant::wf, 8)), reference, "wf at 8 threads, second run");
}

TEST(Deterministic, CornellIdenticalForAnyThreadsAndVariant) { expect_independent_of_threads_and_variant(cornell()); }

TEST(Deterministic, TexturedSceneIdenticalForAnyThreadsAndVariant) {
  const TexturedScene scene;
  expect_independent_of_threads_and_variant(scene.desc());
}

TEST(Deterministic, TwoBouncesIdentical) {
  SceneDesc desc = cornell();
  desc.render.bounces = 2;
  const Result reference = render(desc, options(CacheVariant::wf, 1));
  for (CacheVariant v : {CacheVariant::wf, CacheVariant::lw})
    expect_identical(render(desc, options(v, 3)), reference, std::string(variant_name(v)) + " at 3 threads, 2 bounces");
}

TEST(Deterministic, FreeModeDiffersInRecordOrder) {
  // Not a promise of the free mode, the check that the test above exercises the deterministic
  // passes: free renders at 2 threads publish records as threads finish them, in another order
  // or number than the deterministic passes (on any machine: the passes differ in strides).
  const SceneDesc desc = cornell();
  const Result deterministic = render(desc, options(CacheVariant::wf, 2));
  const Result free = render(desc, options(CacheVariant::wf, 2, false));
  EXPECT_FALSE(free.cache_file == deterministic.cache_file);
}

TEST(Deterministic, OrbitFramesIdenticalAtOneAndTwoThreads) {
  SceneDesc desc = cornell();
  desc.camera.width = 48;
  desc.camera.height = 32;
  constexpr int kFrames = 5;
  const Scene scene = load_scene(desc);
  std::vector<Result> frames[2];
  for (int threads : {1, 2}) {
    Renderer renderer(scene, desc, options(CacheVariant::wf, threads));
    for (int f = 0; f < kFrames; ++f) {
      renderer.set_camera(camera_for_frame(desc, f, kFrames, true));
      RenderStats stats;
      const Film film = renderer.render_frame(stats);
      frames[threads - 1].push_back({film.pixels, records_of(renderer.cache()->global()), {}});
    }
  }
  for (int f = 0; f < kFrames; ++f) expect_identical(frames[1][f], frames[0][f], "frame " + std::to_string(f + 1));
  EXPECT_GT(frames[0].back().records.size(), frames[0].front().records.size()) << "later frames should add records";
}

TEST(Deterministic, StatsSayWhetherTheRenderWasDeterministic) {
  test::TempDir dir;
  const std::string base = (test::source_dir() / "scenes" / "cornell.json").string() + " -o " +
                           (dir.path() / "out.hdr").string() + " --width 32 --height 24 --spp 1 --rays-per-record 16 --quiet --stats " +
                           (dir.path() / "stats.json").string();
  // The mode given, else deterministic for one frame and free for animations (render_command.cpp).
  const std::pair<const char*, bool> modes[] = {
      {"--deterministic", true}, {"--free", false}, {"", false}, {"--frames 2", false}, {"--frames 2 --deterministic", true}};
  for (const auto& [mode, deterministic] : modes) {
    const auto result = test::run_cli_in_process("render " + base + " " + mode);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    std::ifstream in(dir.path() / "stats.json");
    const auto stats = nlohmann::json::parse(in);
    EXPECT_EQ(stats.at("deterministic").get<bool>(), deterministic) << mode;
  }
}

}  // namespace
}  // namespace icr
