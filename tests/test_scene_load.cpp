/*
 * test_scene_load.cpp: every real scene of ../shared/scenes loads through the project's scene
 * files (scenes/NAME.json) with the triangle and MTL material counts of its PROVENANCE.txt and
 * ../shared/README.md, and the project's own Cornell mesh (data/cornell) is the benchmark mesh.
 *
 * Triangles are counted as the OBJ has them: loaded + skipped as degenerate, minus the 2
 * triangles of each quad light that the scene file adds. Without ../shared/scenes (or
 * ICRENDER_SHARED_SCENES) every test here is skipped, naming the missing folder.
 */
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/assets.h"
#include "scene/scene.h"
#include "scene/scene_desc.h"
#include "support.h"

namespace icr {
namespace {

namespace fs = std::filesystem;

// The shared scenes folder, or empty; `why` says which folder is missing.
fs::path shared_folder(const std::string& scene_folder, std::string& why) {
  const fs::path shared = test::shared_scenes();
  if (shared.empty()) {
    why = "shared scenes folder missing: " + (test::source_dir() / ".." / "shared" / "scenes").lexically_normal().string() +
          " does not exist (set ICRENDER_SHARED_SCENES to another copy)";
    return {};
  }
  if (!fs::is_directory(shared)) {
    why = "shared scenes folder missing: " + shared.string() + " (from ICRENDER_SHARED_SCENES) does not exist";
    return {};
  }
  if (!fs::is_directory(shared / scene_folder)) {
    why = "shared scene folder missing: " + (shared / scene_folder).string();
    return {};
  }
  return shared;
}

struct Expected {
  const char* scene_file;     // in scenes/, or nullptr: a minimal scene made here
  const char* shared_folder;  // in ../shared/scenes
  const char* obj;            // the OBJ the scene file must reference, relative to the shared folder
  size_t triangles;           // as in PROVENANCE.txt / ../shared/README.md
  size_t materials;           // newmtl entries of the OBJ's MTL
  size_t emissive_triangles;  // triangles with a Ke material in the OBJ itself
};

struct Loaded {
  SceneDesc desc;
  Scene scene;
};

Loaded load(const Expected& e, const fs::path& shared) {
  const AssetPaths assets({shared.string()});
  SceneDesc desc;
  if (e.scene_file) {
    desc = load_scene_desc(test::source_dir() / "scenes" / e.scene_file, assets);
  } else {
    const std::string text = std::string(R"({"camera": {"eye": [0, 0, -1], "look_at": [0, 0, 0], "fov": 40},
                                              "meshes": [{"file": ")") + e.obj + R"("}]})";
    desc = parse_scene_desc(text, test::source_dir() / "scenes" / "inline.json", assets);
  }
  Scene scene = load_scene(desc);
  return {std::move(desc), std::move(scene)};
}

void check_counts(const Expected& e) {
  std::string why;
  const fs::path shared = shared_folder(e.shared_folder, why);
  if (shared.empty()) GTEST_SKIP() << why;
  const Loaded l = load(e, shared);
  ASSERT_EQ(l.desc.meshes.size(), 1u);
  EXPECT_TRUE(fs::equivalent(l.desc.meshes[0].path, shared / e.obj))
      << "the scene references " << l.desc.meshes[0].path << ", not " << (shared / e.obj);
  const Scene& s = l.scene;
  const size_t quad_triangles = 2 * l.desc.quad_lights.size();
  ASSERT_GE(s.triangle_count() + s.report.degenerate_skipped, quad_triangles);
  EXPECT_EQ(s.triangle_count() + s.report.degenerate_skipped - quad_triangles, e.triangles)
      << "loaded " << s.triangle_count() << ", degenerate skipped " << s.report.degenerate_skipped
      << ", quad-light triangles " << quad_triangles;
  EXPECT_EQ(s.mesh_material_count, e.materials);

  // Emitters in the mesh itself (quad lights come after the mesh's triangles).
  size_t emissive = 0;
  for (size_t t = 0; t + quad_triangles < s.triangle_count(); ++t)
    if (s.materials[s.tri_material[t]].emissive()) ++emissive;
  EXPECT_EQ(emissive, e.emissive_triangles);
  for (size_t t = s.triangle_count() - quad_triangles; t < s.triangle_count(); ++t)
    EXPECT_TRUE(s.materials[s.tri_material[t]].emissive()) << "quad-light triangle " << t;

  // A scene without emitters of its own must bring light.
  const bool lit = emissive > 0 || quad_triangles > 0 || l.desc.sun.enabled || max_component(l.desc.sky) > 0;
  EXPECT_TRUE(lit) << e.shared_folder << ": the scene has no light";
  // And every light of it can reach the scene (no sun below the horizon, no quad facing away).
  // (The report's other warnings are MTL materials adjusted at load, e.g. the classroom's
  // Whiteboard3 of Kd 1 + Ks 0.04, scaled down: the files' own terms, not errors of ours.)
  for (const auto& w : s.report.warnings)
    if (w.rfind("quad_lights", 0) == 0 || w.rfind("sun:", 0) == 0) ADD_FAILURE() << e.shared_folder << ": " << w;
}

TEST(SceneLoad, CornellBenchmark) {
  check_counts({nullptr, "cornell-benchmark", "cornell-benchmark/cornell.obj", 32, 4, 2});
}

TEST(SceneLoad, CornellBoxOriginal) {
  check_counts({"cornell-box-original.json", "cornell-box", "cornell-box/CornellBox-Original.obj", 36, 8, 2});
}

TEST(SceneLoad, Sponza) {
  check_counts({"sponza.json", "sponza", "sponza/sponza.obj", 66445 + 960, 20, 960});
}

TEST(SceneLoad, SponzaSun) {
  check_counts({"sponza-sun.json", "sponza", "sponza/sponza.obj", 66445 + 960, 20, 960});
}

TEST(SceneLoad, Conference) {
  check_counts({"conference.json", "conference", "conference/conference.obj", 331179, 0, 0});
}

TEST(SceneLoad, VeachBidir) {
  check_counts({"veach-bidir.json", "veach-bidir", "veach-bidir/veach-bidir.obj", 11544, 6, 4});
}

TEST(SceneLoad, Classroom) {
  check_counts({"classroom.json", "classroom", "classroom/classroom.obj", 103832, 44, 0});
}

// The project's own Cornell mesh (data/cornell, used by scenes/cornell.json) is the benchmark
// mesh: the same triangles with the same vertex positions and the same materials.
TEST(SceneLoad, DataCornellEqualsBenchmarkMesh) {
  std::string why;
  const fs::path shared = shared_folder("cornell-benchmark", why);
  if (shared.empty()) GTEST_SKIP() << why;
  const Loaded ours = [&] {
    const AssetPaths assets({shared.string()});
    SceneDesc desc = load_scene_desc(test::source_dir() / "scenes" / "cornell.json", assets);
    Scene scene = load_scene(desc);
    return Loaded{std::move(desc), std::move(scene)};
  }();
  const Loaded bench = load({nullptr, "cornell-benchmark", "cornell-benchmark/cornell.obj", 32, 4, 2}, shared);
  ASSERT_EQ(ours.desc.meshes.size(), 1u);
  EXPECT_EQ(ours.desc.meshes[0].path.filename(), "cornell.obj");
  EXPECT_TRUE(ours.desc.quad_lights.empty());
  const Scene& a = ours.scene;
  const Scene& b = bench.scene;
  ASSERT_EQ(a.triangle_count(), b.triangle_count());
  EXPECT_EQ(a.report.degenerate_skipped, b.report.degenerate_skipped);
  EXPECT_EQ(a.mesh_material_count, b.mesh_material_count);
  for (size_t t = 0; t < a.triangle_count(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const Vec3 pa = a.vertex(t, c), pb = b.vertex(t, c);
      EXPECT_TRUE(pa.x == pb.x && pa.y == pb.y && pa.z == pb.z)
          << "triangle " << t << " corner " << c << ": (" << pa.x << ", " << pa.y << ", " << pa.z << ") vs ("
          << pb.x << ", " << pb.y << ", " << pb.z << ")";
    }
    const Material& ma = a.materials[a.tri_material[t]];
    const Material& mb = b.materials[b.tri_material[t]];
    EXPECT_EQ(ma.name, mb.name) << "triangle " << t;
    EXPECT_TRUE(ma.kd.x == mb.kd.x && ma.kd.y == mb.kd.y && ma.kd.z == mb.kd.z) << "triangle " << t << " Kd";
    EXPECT_TRUE(ma.ke.x == mb.ke.x && ma.ke.y == mb.ke.y && ma.ke.z == mb.ke.z) << "triangle " << t << " Ke";
    EXPECT_EQ(ma.kd_texture < 0, mb.kd_texture < 0) << "triangle " << t;
  }
}

}  // namespace
}  // namespace icr
