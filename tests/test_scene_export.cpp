/*
 * test_scene_export.cpp: GET /scene.json's file (view/scene_export.h): the current camera written
 * in, mesh files relative to the scene file's folder, so that the file loads when saved there and
 * still loads after that folder, meshes and all, has moved; absolute names outside it stay.
 */
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/assets.h"
#include "scene/scene_desc.h"
#include "support.h"
#include "view/scene_export.h"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace icr::test {
namespace {

constexpr const char* kCamera = R"("camera": {"eye": [278, 273, -800], "look_at": [278, 273, 0], "fov": 39.3})";

class SceneExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("icr_scene_export_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "a");
    fs::copy(source_dir() / "data" / "cornell", root_ / "a" / "meshes", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(root_); }
  static void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }
  fs::path root_;
};

TEST_F(SceneExportTest, MeshesAreRelativeToTheSceneFolderAndMoveWithIt) {
  write(root_ / "a" / "scene.json", std::string("{") + kCamera + R"(, "meshes": [{"file": "meshes/cornell.obj"}]})");
  const SceneDesc desc = load_scene_desc(root_ / "a" / "scene.json", AssetPaths());
  CameraDesc moved = desc.camera;
  moved.eye = Vec3(300, 280, -700);
  const json out = json::parse(view::SceneExport(desc).with(moved, desc.render));
  EXPECT_EQ(out["meshes"][0]["file"], "meshes/cornell.obj");
  EXPECT_EQ(out["camera"]["eye"], (json{300.0, 280.0, -700.0}));
  write(root_ / "a" / "view.json", out.dump());
  fs::rename(root_ / "a", root_ / "moved");
  const SceneDesc again = load_scene_desc(root_ / "moved" / "view.json", AssetPaths());
  EXPECT_TRUE(fs::equivalent(again.meshes.at(0).path, root_ / "moved" / "meshes" / "cornell.obj"));
  EXPECT_EQ(again.camera.eye.x, 300.0f);
}

TEST_F(SceneExportTest, AResolvedNameBecomesTheWayThereFromTheSceneFolder) {
  fs::create_directories(root_ / "a" / "scenes");
  const fs::path mesh = fs::canonical(root_ / "a" / "meshes" / "cornell.obj");
  // Absolute outside the scene's folder: kept absolute (the scene file moves alone).
  write(root_ / "a" / "scenes" / "abs.json", std::string("{") + kCamera + R"(, "meshes": [{"file": ")" + mesh.string() + R"("}]})");
  const SceneDesc abs_desc = load_scene_desc(root_ / "a" / "scenes" / "abs.json", AssetPaths());
  EXPECT_EQ(json::parse(view::SceneExport(abs_desc).with(abs_desc.camera, abs_desc.render))["meshes"][0]["file"],
            mesh.string());
  // Relative, found through the asset search path: written as the way from the scene's folder.
  write(root_ / "a" / "scenes" / "rel.json", std::string("{") + kCamera + R"(, "meshes": [{"file": "cornell.obj"}]})");
  const SceneDesc rel_desc = load_scene_desc(root_ / "a" / "scenes" / "rel.json", AssetPaths({(root_ / "a" / "meshes").string()}));
  const std::string written =
      json::parse(view::SceneExport(rel_desc).with(rel_desc.camera, rel_desc.render))["meshes"][0]["file"];
  EXPECT_EQ(written, "../meshes/cornell.obj");
  EXPECT_EQ(view::mesh_reference(mesh, mesh.string(), root_ / "a"), "meshes/cornell.obj") << "absolute inside: relative";
}

TEST(SceneExport, TheBenchmarkCornellBoxKeepsItsRelativeMesh) {
  const SceneDesc desc = load_scene_desc(source_dir() / "scenes" / "cornell.json", AssetPaths());
  const json out = json::parse(view::SceneExport(desc).with(desc.camera, desc.render));
  EXPECT_EQ(out["meshes"][0]["file"], "../data/cornell/cornell.obj");
}

}  // namespace
}  // namespace icr::test
