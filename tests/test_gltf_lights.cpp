/*
 * test_gltf_lights.cpp: glTF's punctual lights and the metallic-roughness mapping.
 * - KHR_lights_punctual's candela become W/sr at 683 lm/W; a spot's falloff follows the
 *   specification; a node given as a matrix places its children.
 * - A glossy metal floor under a point light reflects it by its lobe evaluated at the light's
 *   direction, the analytic value, through the camera path (--gi none and --gi path).
 * - An MTL `Pm 1 Pr 0.1` material loads as a tinted glossy lobe and renders as a metal: its
 *   reflection of a light is a bright tinted highlight on an otherwise dark floor (a diffuse
 *   floor would be lit evenly).
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "accel/accel.h"
#include "gi/camera_path.h"
#include "scene/camera.h"
#include "light/lights.h"
#include "render_support.h"
#include "scene/gltf.h"
#include "scene/pbr.h"
#include "support.h"

namespace icr {
namespace {

// A floor quad and, from `extra`, the rest of a glTF: lights, nodes and the floor's material
// (none: the default one). Written into `dir`.
std::filesystem::path floor_gltf(const test::TempDir& dir, const std::string& lights, const std::string& light_nodes,
                                 const std::string& material = "") {
  const float positions[] = {-5, 0, -5, -5, 0, 5, 5, 0, 5, 5, 0, -5};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string bin(reinterpret_cast<const char*>(positions), sizeof positions);
  bin.append(reinterpret_cast<const char*>(indices), sizeof indices);
  dir.write("floor.bin", bin);
  const std::string json = R"({"asset": {"version": "2.0"}, "scene": 0,
    "scenes": [{"nodes": [0)" + std::string(light_nodes.empty() ? "" : ", 1") + R"(]}],
    "nodes": [{"mesh": 0})" + (light_nodes.empty() ? "" : ", " + light_nodes) + R"(],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)" +
                           (material.empty() ? "" : ", \"material\": 0") + R"(}]}],)" +
                           (material.empty() ? "" : "\"materials\": [" + material + "],") + R"(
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

// A glossy metal floor (base colour 0.8, 0.6, 0.4, roughness 0.4: a Phong lobe of exponent
// 0.5 / 0.4^4 - 0.5 = 19.03, no diffuse part) under a point light of 1 W/sr at (0, 2, 0),
// seen along rays that meet the floor at x: the radiance is the lobe at the light's direction,
// ks (N + 2) / (2 pi) cos^N(alpha) I cos(theta_i) / d^2, to float precision, for the camera path
// of --gi none and --gi path alike (no MIS: a lobe's ray never meets a delta light).
TEST(GltfLights, GlossyVertexSeesAPointLightThroughItsLobe) {
  test::TempDir dir;
  SceneDesc desc;
  MeshDesc mesh;
  mesh.path = floor_gltf(dir, R"({"type": "point", "intensity": 683})",
                         R"({"translation": [0, 2, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})",
                         R"({"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1], "metallicFactor": 1,
                             "roughnessFactor": 0.4}})");
  desc.meshes.push_back(mesh);
  const Scene scene = load_scene(desc);
  const Material& m = scene.materials[scene.tri_material[0]];
  ASSERT_TRUE(m.glossy());
  ASSERT_EQ(max_component(m.kd), 0.0f);
  const float n = m.phong_exponent;
  EXPECT_NEAR(n, 0.5f / std::pow(0.4f, 4.0f) - 0.5f, 1e-3f);
  const Accel accel(scene);
  const Lights lights(scene, accel, desc.sun, desc.sky);
  const Camera camera(desc.camera);
  for (const GiMode gi : {GiMode::none, GiMode::path}) {
    RenderSettings settings;
    settings.gi = gi;
    const ShadingContext ctx{scene, accel, lights, camera, settings};
    const Vec3 eye(-3, 1.5f, 0.5f);
    for (const float x : {-1.71f, -1.2f, -0.8f}) {  // at the light's mirror image (x = -1.71) and off it
      const Vec3 hit(x, 0, 0.29f);
      const Vec3 dir = normalize(hit - eye);
      RayCounts counts;
      const auto none = [](const SurfacePoint&, float) { return Vec3(0); };
      const Vec3 got = camera_path_radiance(ctx, eye, dir, none, 7, counts);
      const Vec3 wo = -dir, to_light = Vec3(0, 2, 0) - hit, wi = normalize(to_light);
      const Vec3 mirror = Vec3(-wo.x, wo.y, -wo.z);
      const float f = (n + 2) / (2 * kPi) * std::pow(std::max(0.0f, dot(mirror, wi)), n);
      const float expected = f * wi.y / dot(to_light, to_light);
      EXPECT_NEAR(got.x, 0.8f * expected, 1e-4f * expected + 1e-7f) << "x = " << x;
      EXPECT_NEAR(got.z, 0.4f * expected, 1e-4f * expected + 1e-7f) << "x = " << x;
      EXPECT_GT(expected, 1e-3f);
    }
  }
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
