/*
 * test_gltf.cpp: glTF 2.0 scenes and the PBR terms of MTL.
 * - data/gltf/twin.gltf (made by scenes/tools/obj_to_gltf.py from twin.json with --group: every
 *   node under one transformed parent, a camera, a textured floor, a MASK cut-out fence, an
 *   emissive quad, a directional light) renders as its scene file twin.json does (direct light:
 *   RMSE at most 0.01 at 96x64, the cut-out's texel edges being a threshold in glTF and a
 *   probability in MTL); its .glb (embedded buffer and images) loads to the same scene.
 * - Node transforms (translation, rotation, scale under a parent; a matrix) put the vertices and
 *   lights where they belong; a scene file may name the glTF in its meshes (its transform on top,
 *   the glTF's sun along); KHR_lights_punctual's units convert at 683 lm/W, a spot's falloff
 *   follows the specification; the camera's aspect ratio sets the side --width or --height
 *   leaves out, and --camera names a camera.
 * - An MTL `Pm 1 Pr 0.1` material loads as a tinted glossy lobe and renders as a metal: its
 *   reflection of a light is a bright tinted highlight on an otherwise dark floor (a diffuse
 *   floor would be lit evenly).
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

// A floor quad and, from `extra`, the rest of a glTF: lights, nodes. Written into `dir`.
std::filesystem::path floor_gltf(const test::TempDir& dir, const std::string& lights, const std::string& light_nodes) {
  const float positions[] = {-5, 0, -5, -5, 0, 5, 5, 0, 5, 5, 0, -5};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string bin(reinterpret_cast<const char*>(positions), sizeof positions);
  bin.append(reinterpret_cast<const char*>(indices), sizeof indices);
  dir.write("floor.bin", bin);
  const std::string json = R"({"asset": {"version": "2.0"}, "scene": 0,
    "scenes": [{"nodes": [0)" + std::string(light_nodes.empty() ? "" : ", 1") + R"(]}],
    "nodes": [{"mesh": 0})" + (light_nodes.empty() ? "" : ", " + light_nodes) + R"(],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "buffers": [{"uri": "floor.bin", "byteLength": 60}],
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [)" + lights + "]}}}";
  return dir.write("floor.gltf", json);
}

TEST(GltfLights, PointLightCandelaBecomeWattsPerSteradianAt683) {
  test::TempDir dir;
  SceneDesc desc;
  MeshDesc mesh;
  mesh.path = floor_gltf(dir, R"({"type": "point", "color": [1, 0.5, 0.25], "intensity": 683})",
                         R"({"translation": [0, 2, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})");
  desc.meshes.push_back(mesh);
  const Scene scene = load_scene(desc);
  ASSERT_EQ(scene.point_lights.size(), 1u);
  EXPECT_FLOAT_EQ(scene.point_lights[0].intensity.x, 1.0f);
  EXPECT_FLOAT_EQ(scene.point_lights[0].intensity.y, 0.5f);
  EXPECT_FLOAT_EQ(scene.point_lights[0].position.y, 2.0f);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  RayCounts counts;
  // At (1.5, 0, 0): d^2 = 6.25, cos = 2 / 2.5.
  const Vec3 e = lights.irradiance({1.5f, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 0.5f}, counts);
  EXPECT_NEAR(e.x, 1.0f * 0.8f / 6.25f, 1e-5f);
  EXPECT_NEAR(e.z, 0.25f * 0.8f / 6.25f, 1e-5f);
  // From below the floor the light is shadowed.
  const Vec3 below = lights.irradiance({1.5f, -1, 0}, {0, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 0.5f}, counts);
  EXPECT_EQ(max_component(below), 0.0f);
}

TEST(GltfLights, SpotLightFallsOffBetweenItsCones) {
  test::TempDir dir;
  SceneDesc desc;
  MeshDesc mesh;
  // Pointing down (the node turns -z onto -y), inner cone 0.2 rad, outer 0.4.
  mesh.path = floor_gltf(dir, R"({"type": "spot", "intensity": 683, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.4}})",
                         R"({"translation": [0, 2, 0], "rotation": [-0.7071068, 0, 0, 0.7071068],
                             "extensions": {"KHR_lights_punctual": {"light": 0}}})");
  desc.meshes.push_back(mesh);
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  RayCounts counts;
  auto at = [&](float x) { return lights.irradiance({x, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 0.5f}, counts).x; };
  EXPECT_NEAR(at(0), 1.0f / 4.0f, 1e-5f);                        // on the axis: full
  EXPECT_EQ(at(2 * std::tan(0.5f)), 0.0f);                        // outside the outer cone
  const float x = 2 * std::tan(0.3f), c = std::cos(0.3f);         // half-way in angle
  const float t = (c - std::cos(0.4f)) / (std::cos(0.2f) - std::cos(0.4f));
  EXPECT_NEAR(at(x), t * t * c * c * c / 4.0f, 1e-4f);            // cos / d^2 with d = 2 / cos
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

TEST(GltfLights, MatrixNodesPlaceTheirChildren) {
  test::TempDir dir;
  SceneDesc desc;
  MeshDesc mesh;
  // A parent node given as a matrix (scale 2, then translate by (1, 3, 0)) holds the light at (0, 1, 0).
  mesh.path = floor_gltf(dir, R"({"type": "point", "intensity": 1})",
                         R"({"matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 1,3,0,1], "children": [2]},
                            {"translation": [0, 1, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})");
  desc.meshes.push_back(mesh);
  const Scene scene = load_scene(desc);
  ASSERT_EQ(scene.point_lights.size(), 1u);
  EXPECT_FLOAT_EQ(scene.point_lights[0].position.x, 1.0f);
  EXPECT_FLOAT_EQ(scene.point_lights[0].position.y, 5.0f);
  EXPECT_FLOAT_EQ(scene.point_lights[0].intensity.x, 1.0f / 683.0f);
}

// ---- MTL's PBR terms ----

const std::string kMetalMtl = "newmtl metal\nKd 0.9 0.6 0.2\nPm 1\nPr 0.1\n";

TEST(MtlPbr, MetalLoadsAsATintedGlossyLobe) {
  test::TempDir dir;
  dir.write("m.mtl", kMetalMtl);
  SceneDesc desc;
  MeshDesc mesh;
  mesh.path = dir.write("m.obj", "mtllib m.mtl\nusemtl metal\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 4 3\nf 1 3 2\n");
  desc.meshes.push_back(mesh);
  const Scene scene = load_scene(desc);
  const Material& m = scene.materials[scene.tri_material[0]];
  EXPECT_EQ(m.kind, SurfaceKind::diffuse);
  EXPECT_TRUE(m.glossy());
  EXPECT_NEAR(m.ks.x, 0.9f, 1e-5f);
  EXPECT_NEAR(m.ks.z, 0.2f, 1e-5f);
  EXPECT_EQ(max_component(m.kd), 0.0f) << "a metal has no diffuse part";
  EXPECT_NEAR(m.phong_exponent, roughness_to_exponent(0.1f), 1e-3f);
  EXPECT_GT(m.phong_exponent, 1000.0f);
}

TEST(MtlPbr, MetalRendersAsATintedGlossyHighlight) {
  test::TempDir dir;
  dir.write("m.mtl", kMetalMtl);
  dir.write("m.obj", "mtllib m.mtl\nusemtl metal\nv -4 0 -6\nv 4 0 -6\nv 4 0 3\nv -4 0 3\nf 1 4 3\nf 1 3 2\n");
  // The light hangs above the floor out of the camera's view; its mirror image lies in it.
  const auto scene_file = dir.write("scene.json", R"({
    "camera": {"eye": [0, 1, 2], "look_at": [0, 0, -1], "fov": 50, "width": 48, "height": 32},
    "meshes": [{"file": "m.obj"}],
    "quad_lights": [{"corner": [-0.4, 2, -2.4], "edge_u": [0.8, 0, 0], "edge_v": [0, 0, 0.8], "radiance": [10, 10, 10]}],
    "render": {"gi": "none", "spp": 16, "noise_threshold": 0}})");
  const Film film = test::render_desc(test::load_desc(scene_file), CacheVariant::wf, 2).film;
  std::vector<float> lum;
  size_t brightest = 0;
  for (size_t i = 0; i < film.pixels.size(); ++i) {
    lum.push_back(luminance(film.pixels[i]));
    if (lum.back() > lum[brightest]) brightest = i;
  }
  std::vector<float> sorted = lum;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  const float median = sorted[sorted.size() / 2];
  const Vec3 peak = film.pixels[brightest];
  EXPECT_GT(lum[brightest], 1.0f) << "the light's reflection";
  EXPECT_GT(lum[brightest], 20 * median) << "a diffuse floor would be lit evenly";
  EXPECT_GT(peak.x, 3 * peak.z) << "the reflection takes the metal's colour";
  const size_t row = brightest / size_t(film.width);
  EXPECT_GT(row, size_t(film.height) / 2) << "the highlight lies on the floor, below the horizon";
}

}  // namespace
}  // namespace icr
