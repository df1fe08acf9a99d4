/*
 * test_gltf.cpp: glTF 2.0 scenes and the PBR terms of MTL.
 * - data/gltf/twin.gltf (made by scenes/tools/obj_to_gltf.py from twin.json with --group: every
 *   node under one transformed parent, a camera, a textured floor, a MASK cut-out fence, an
 *   emissive quad, a directional light) renders as its scene file twin.json does (direct light:
 *   RMSE at most 0.01 at 96x64, the cut-out's texel edges being a threshold in glTF and a
 *   probability in MTL); its .glb (embedded buffer and images) loads to the same scene.
 * - Node transforms (translation, rotation, scale under a parent) put the vertices where they
 *   belong; a scene file may name the glTF in its meshes (its transform on top, the glTF's sun
 *   along); the camera's aspect ratio sets the side --width or --height leaves out, and
 *   --camera names a camera.
 * Lights and PBR materials: test_gltf_lights.cpp.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "accel/accel.h"
#include "cli_support.h"
#include "film/image_io.h"
#include "light/lights.h"
#include "render_support.h"
#include "scene/gltf.h"
#include "scene/pbr.h"
#include "support.h"

namespace icr {
namespace {

std::filesystem::path data(const std::string& name) { return test::source_dir() / "data" / "gltf" / name; }

SceneDesc small(SceneDesc desc) {
  desc.camera.width = 96;
  desc.camera.height = 64;
  desc.render.gi = GiMode::none;
  desc.render.spp = 8;
  desc.render.noise_threshold = 0;
  return desc;
}

TEST(GltfTwin, RendersAsItsSceneFileTwin) {
  const SceneDesc obj = small(test::load_desc(data("twin.json")));
  const SceneDesc gltf = small(gltf_scene_desc(data("twin.gltf"), ""));
  const Film a = test::render_desc(obj, CacheVariant::wf, 2).film;
  const Film b = test::render_desc(gltf, CacheVariant::wf, 2).film;
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  double mean = 0;
  for (const Vec3& p : a.pixels) mean += luminance(p);
  mean /= double(a.pixels.size());
  EXPECT_GT(mean, 0.05) << "the twin scene is lit";
  EXPECT_LT(rmse(a, b), 0.01);
}

TEST(GltfTwin, CarriesCameraLightsAndMaterials) {
  const SceneDesc obj = test::load_desc(data("twin.json"));
  const SceneDesc gltf = gltf_scene_desc(data("twin.gltf"), "");
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(gltf.camera.eye[c], obj.camera.eye[c], 1e-4f);
    EXPECT_NEAR(normalize(gltf.camera.look_at - gltf.camera.eye)[c], normalize(obj.camera.look_at - obj.camera.eye)[c], 1e-5f);
  }
  EXPECT_NEAR(gltf.camera.vfov_deg, obj.camera.vfov_deg, 1e-4f);
  EXPECT_NEAR(gltf.aspect, 1.5f, 1e-6f);
  const Scene scene = load_scene(gltf);
  ASSERT_TRUE(scene.sun.enabled);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(scene.sun.direction[c], normalize(obj.sun.direction)[c], 1e-5f);
    // The disc's solid angle, 1 - cos(0.27 degrees) in floats, holds 3 digits: the file's lux
    // were converted with doubles.
    EXPECT_NEAR(scene.sun.radiance[c], obj.sun.radiance[c], 3e-3f * obj.sun.radiance[c]);
  }
  auto find = [&](const std::string& name) {
    return std::find_if(scene.materials.begin(), scene.materials.end(), [&](const Material& m) { return m.name == name; });
  };
  ASSERT_NE(find("fence"), scene.materials.end());
  EXPECT_GE(find("fence")->alpha_texture, 0);
  EXPECT_FLOAT_EQ(find("fence")->alpha_cutoff, 0.5f);
  ASSERT_NE(find("floor"), scene.materials.end());
  EXPECT_GE(find("floor")->kd_texture, 0);
  EXPECT_EQ(find("floor")->kind, SurfaceKind::diffuse);
  EXPECT_FALSE(find("floor")->glossy());
  ASSERT_NE(find("quad_light_0"), scene.materials.end());
  EXPECT_NEAR(find("quad_light_0")->ke.x, 6, 1e-5f);
  EXPECT_NEAR(find("quad_light_0")->ke.z, 3, 1e-5f);
}

TEST(GltfTwin, NodeTransformsPutVerticesWhereTheObjHasThem) {
  const Scene obj = load_scene(test::load_desc(data("twin.json")));
  const Scene gltf = load_scene(gltf_scene_desc(data("twin.gltf"), ""));
  ASSERT_EQ(obj.triangle_count(), gltf.triangle_count());
  // The same corners (the two triangulate a quad along either diagonal), to 1e-3.
  auto corners = [](const Scene& s) {
    std::set<std::array<long, 3>> set;
    for (size_t t = 0; t < s.triangle_count(); ++t)
      for (int i = 0; i < 3; ++i) {
        const Vec3 v = s.vertex(t, i);
        set.insert({std::lround(v.x * 1e3f), std::lround(v.y * 1e3f), std::lround(v.z * 1e3f)});
      }
    return set;
  };
  EXPECT_EQ(corners(obj), corners(gltf));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(obj.bounds.lo[c], gltf.bounds.lo[c], 1e-4f);
    EXPECT_NEAR(obj.bounds.hi[c], gltf.bounds.hi[c], 1e-4f);
  }
  for (size_t t = 0; t < obj.triangle_count(); ++t) ASSERT_TRUE(is_finite(gltf.geometric_normal(t)));
}

TEST(GltfTwin, GlbLoadsTheSame) {
  const SceneDesc gltf_desc = gltf_scene_desc(data("twin.gltf"), "");
  const SceneDesc glb_desc = gltf_scene_desc(data("twin.glb"), "");
  const Scene gltf = load_scene(gltf_desc);
  const Scene glb = load_scene(glb_desc);
  EXPECT_EQ(scene_fingerprint(gltf), scene_fingerprint(glb));
  EXPECT_EQ(gltf.corner_uv, glb.corner_uv);
  ASSERT_EQ(gltf.textures.size(), glb.textures.size());
  ASSERT_EQ(gltf.textures.size(), 3u);  // floor, fence, fence's coverage
  for (size_t i = 0; i < gltf.textures.size(); ++i) {
    EXPECT_EQ(gltf.textures[i].width(), glb.textures[i].width());
    for (float u = 0.05f; u < 1; u += 0.1f) {
      const Vec3 x = gltf.textures[i].bilinear(u, 1 - u), y = glb.textures[i].bilinear(u, 1 - u);
      EXPECT_EQ(x.x, y.x);
      EXPECT_EQ(x.z, y.z);
    }
  }
  EXPECT_EQ(gltf_desc.camera.eye.x, glb_desc.camera.eye.x);
  EXPECT_EQ(gltf.sun.radiance.x, glb.sun.radiance.x);
}

TEST(GltfCli, RendersDirectlyWithTheCamerasAspectRatio) {
  test::TempDir dir;
  const auto out = dir.path() / "out.png";
  const auto result = test::run_cli_in_process({"render", data("twin.glb").string(), "-o", out.string(), "--width", "48",
                                                "--gi", "none", "--spp", "1", "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Film film = read_image(out);
  EXPECT_EQ(film.width, 48);
  EXPECT_EQ(film.height, 32);
  const auto refused = test::run_cli_in_process({"render", data("twin.glb").string(), "-o", out.string(), "--camera", "nope"});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("--camera nope: "), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("its cameras: 'camera'"), std::string::npos) << refused.output;
}

TEST(GltfTwin, ASceneFileNamesItInMeshes) {
  test::TempDir dir;
  const auto file = dir.write("scene.json", R"({"camera": {"eye": [0, 1, 4], "look_at": [0, 0, 0], "fov": 40},
    "meshes": [{"file": ")" + data("twin.gltf").string() + R"(", "transform": {"translate": [0, 1, 0]}}]})");
  const Scene from_file = load_scene(test::load_desc(file));
  const Scene alone = load_scene(gltf_scene_desc(data("twin.gltf"), ""));
  ASSERT_EQ(from_file.triangle_count(), alone.triangle_count());
  EXPECT_NEAR(from_file.bounds.lo.y, alone.bounds.lo.y + 1, 1e-5f) << "the scene file's transform applies on top";
  EXPECT_TRUE(from_file.sun.enabled) << "the glTF's directional light comes along";
}

}  // namespace
}  // namespace icr
