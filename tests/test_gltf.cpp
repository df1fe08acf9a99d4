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
 * - Texture references (a one-triangle glTF made in the test, whose TEXCOORD_0 at barycentrics
 *   (b1, b2) is (b1, b2), TEXCOORD_1 the same swapped): a metallicRoughnessTexture maps per
 *   texel (a metal texel: the base colour as its lobe, no diffuse part; a rough dielectric texel:
 *   diffuse base colour, no lobe), texCoord 1 reads TEXCOORD_1, KHR_texture_transform's offset,
 *   rotation and scale (the extension's own example: the lower left quadrant, turned clockwise)
 *   and the samplers' REPEAT, CLAMP_TO_EDGE and MIRRORED_REPEAT give the texels they name, to
 *   1e-5 at texel centres; a texCoord the primitive lacks, an unknown wrap mode and a bad
 *   transform are one-line errors naming the file and the object; normalTexture and
 *   occlusionTexture are named in the note.
 * Lights and PBR materials: test_gltf_lights.cpp.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "accel/accel.h"
#include "core/error.h"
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

// ---- texture references ----

// A 4x4 float texture (EXR: read as linear floats) in quadrants of colour, glTF's v down the
// image: top left red, top right green, bottom left blue, bottom right white.
void write_quadrants(const test::TempDir& dir, const std::string& name) {
  Film film(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      film.at(x, y) = y < 2 ? (x < 2 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)) : (x < 2 ? Vec3(0, 0, 1) : Vec3(1, 1, 1));
  write_image(dir.path() / name, film);
}

// A 4x1 ramp: texel x holds (x + 1) / 4 in every channel.
void write_ramp(const test::TempDir& dir, const std::string& name) {
  Film film(4, 1);
  for (int x = 0; x < 4; ++x) film.at(x, 0) = Vec3(float(x + 1) / 4);
  write_image(dir.path() / name, film);
}

// One triangle (0,0,0), (1,0,0), (0,0,1) whose TEXCOORD_0 are (0,0), (1,0), (0,1) and
// TEXCOORD_1 (0,0), (0,1), (1,0) (with `uv1`), material 0 as `material` gives it, textures,
// images and samplers from the arguments. Returns the .gltf's path.
std::filesystem::path triangle_gltf(const test::TempDir& dir, const std::string& material, const std::string& textures,
                                    const std::string& images, const std::string& samplers = "[]", bool uv1 = true) {
  const float data[] = {0, 0, 0, 1, 0, 0, 0, 0, 1, /* uv0 */ 0, 0, 1, 0, 0, 1, /* uv1 */ 0, 0, 0, 1, 1, 0};
  dir.write("tri.bin", std::string(reinterpret_cast<const char*>(data), sizeof data));
  const std::string attributes = std::string(R"({"POSITION": 0, "TEXCOORD_0": 1)") + (uv1 ? R"(, "TEXCOORD_1": 2})" : "}");
  return dir.write("tri.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": )" + attributes + R"(, "material": 0}]}],
    "materials": [)" + material + R"(], "textures": )" + textures + R"(, "images": )" + images +
                                         R"(, "samplers": )" + samplers + R"(,
    "extensionsUsed": ["KHR_texture_transform"],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                    {"buffer": 0, "byteOffset": 60, "byteLength": 24}],
    "buffers": [{"uri": "tri.bin", "byteLength": 84}]})");
}

Scene load_gltf(const std::filesystem::path& file) {
  SceneDesc desc;
  MeshDesc mesh;
  mesh.path = file;
  desc.meshes.push_back(mesh);
  return load_scene(desc);
}

// The message of the InputError that loading `file` throws ("" where it loads).
std::string load_error(const std::filesystem::path& file) {
  try {
    load_gltf(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_near(Vec3 got, Vec3 want, const std::string& where) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5f) << where << " channel " << c;
}

TEST(GltfTextures, MetallicRoughnessTextureMapsPerTexel) {
  test::TempDir dir;
  // 2x1: the left texel metal (B 1) and smooth (G 0.2), the right one a rough dielectric (B 0, G 1).
  Film mr(2, 1);
  mr.at(0, 0) = Vec3(0, 0.2f, 1);
  mr.at(1, 0) = Vec3(0, 1, 0);
  write_image(dir.path() / "mr.exr", mr);
  const auto file = triangle_gltf(dir, R"({"name": "patchy", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1],
      "metallicRoughnessTexture": {"index": 0}}, "normalTexture": {"index": 0}, "occlusionTexture": {"index": 0}})",
                                  R"([{"source": 0, "sampler": 0}])", R"([{"uri": "mr.exr"}])",
                                  R"([{"wrapS": 33071, "wrapT": 33071}])");
  const Scene scene = load_gltf(file);
  const Material& m = scene.materials[scene.tri_material[0]];
  EXPECT_EQ(m.kind, SurfaceKind::diffuse);
  EXPECT_TRUE(m.glossy()) << "a lobe material: its texels may be smooth";
  ASSERT_GE(m.mr_texture, 0);
  const SurfaceTerms metal = scene.terms(0, 0.25f, 0.5f), rough = scene.terms(0, 0.75f, 0.2f);
  expect_near(metal.ks, Vec3(0.8f, 0.6f, 0.4f), "metal texel's lobe");
  expect_near(metal.albedo, Vec3(0), "metal texel's diffuse part");
  EXPECT_NEAR(metal.exponent, roughness_to_exponent(0.2f), 1e-2f);
  expect_near(rough.ks, Vec3(0), "rough texel's lobe (folded)");
  expect_near(rough.albedo, Vec3(0.8f, 0.6f, 0.4f), "rough texel's diffuse part");
  expect_near(scene.albedo(0, 0.75f, 0.2f), rough.albedo, "albedo() agrees with terms()");
  ASSERT_EQ(scene.report.unsupported.size(), 1u);
  const std::string& note = scene.report.unsupported[0];
  EXPECT_NE(note.find("normalTexture ('patchy')"), std::string::npos) << note;
  EXPECT_NE(note.find("occlusionTexture ('patchy')"), std::string::npos) << note;
  EXPECT_EQ(note.find("metallicRoughnessTexture"), std::string::npos) << note;
}

TEST(GltfTextures, TexCoordOneReadsTexcoord1) {
  test::TempDir dir;
  write_quadrants(dir, "q.exr");
  const std::string images = R"([{"uri": "q.exr"}])", textures = R"([{"source": 0}])";
  // TEXCOORD_0 at (b1, b2) = (0.25, 0.75) is the bottom left quadrant (blue); TEXCOORD_1 there
  // is (0.75, 0.25), the top right one (green).
  const Scene zero = load_gltf(triangle_gltf(dir, R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0}})",
                                             textures, images));
  expect_near(zero.albedo(0, 0.25f, 0.75f), Vec3(0, 0, 0.999f), "texCoord 0");
  const Scene one = load_gltf(triangle_gltf(
      dir, R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}, "metallicFactor": 0}})", textures, images));
  expect_near(one.albedo(0, 0.25f, 0.75f), Vec3(0, 0.999f, 0), "texCoord 1");
  EXPECT_TRUE(one.report.unsupported.empty()) << one.report.unsupported[0];
  // The same material on a primitive without TEXCOORD_1: one line naming the file, the primitive and the material.
  const std::string error = load_error(triangle_gltf(
      dir, R"({"name": "lightmapped", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}}})", textures,
      images, "[]", false));
  EXPECT_NE(error.find("tri.gltf: mesh 0 primitive 0: its material 'lightmapped' reads texCoord 1, but the primitive has no TEXCOORD_1"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(GltfTextures, TextureTransformFollowsTheExtensionsExample) {
  test::TempDir dir;
  write_quadrants(dir, "q.exr");
  // "The lower left quadrant of the source image, rotated clockwise 90 degrees": the triangle's
  // uv (0.5, 0.5) lands at (0.25, 0.75), the blue quadrant's centre; the rotation the other way
  // round would land at (-0.25, 1.25), the green one's under REPEAT.
  const auto file = triangle_gltf(dir, R"({"pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 0,
      "extensions": {"KHR_texture_transform": {"offset": [0, 1], "rotation": 1.57079632679, "scale": [0.5, 0.5]}}}}})",
                                  R"([{"source": 0}])", R"([{"uri": "q.exr"}])");
  const Scene scene = load_gltf(file);
  const Material& m = scene.materials[scene.tri_material[0]];
  EXPECT_TRUE(m.kd_map.transformed);
  expect_near(scene.albedo(0, 0.5f, 0.5f), Vec3(0, 0, 0.999f), "uv (0.5, 0.5)");
  // (0.3, 0.6) -> scale (0.15, 0.3) -> rotate (0.3, -0.15) -> offset (0.3, 0.85): still blue.
  expect_near(scene.albedo(0, 0.3f, 0.6f), Vec3(0, 0, 0.999f), "uv (0.3, 0.6)");
  // Its texCoord overrides the reference's.
  const Scene over = load_gltf(triangle_gltf(dir, R"({"pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 0,
      "extensions": {"KHR_texture_transform": {"texCoord": 1}}}}})", R"([{"source": 0}])", R"([{"uri": "q.exr"}])"));
  EXPECT_EQ(over.materials[over.tri_material[0]].kd_map.set, 1);
  expect_near(over.albedo(0, 0.25f, 0.75f), Vec3(0, 0.999f, 0), "texCoord 1 from the extension");
  const std::string error = load_error(triangle_gltf(dir, R"({"name": "bad", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
      "extensions": {"KHR_texture_transform": {"scale": [2]}}}}})", R"([{"source": 0}])", R"([{"uri": "q.exr"}])"));
  EXPECT_NE(error.find("tri.gltf: material 'bad': KHR_texture_transform's scale must be two numbers"), std::string::npos) << error;
}

TEST(GltfTextures, SamplersWrapEachAxis) {
  test::TempDir dir;
  write_ramp(dir, "ramp.exr");
  // Texel centres of the ramp lie at u = 0.125 + k / 4. wrapS varies, wrapT is REPEAT (one row).
  auto albedo_at = [&](int wrap_s, float u) {
    const Scene scene = load_gltf(triangle_gltf(dir, R"({"pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 0}}})",
                                                R"([{"source": 0, "sampler": 0}])", R"([{"uri": "ramp.exr"}])",
                                                R"([{"wrapS": )" + std::to_string(wrap_s) + "}]"));
    return scene.albedo(0, u, 0.1f).x;  // outside the triangle: barycentrics extrapolate the coordinates
  };
  EXPECT_NEAR(albedo_at(10497, 1.375f), 0.5f, 1e-5f);    // REPEAT: 0.375, texel 1
  EXPECT_NEAR(albedo_at(10497, -0.125f), 1.0f * 0.999f, 1e-5f);  // REPEAT: 0.875, texel 3
  EXPECT_NEAR(albedo_at(33071, 1.375f), 0.999f, 1e-5f);  // CLAMP_TO_EDGE: the last texel
  EXPECT_NEAR(albedo_at(33071, -0.7f), 0.25f, 1e-5f);    // CLAMP_TO_EDGE: the first
  EXPECT_NEAR(albedo_at(33648, 1.375f), 0.75f, 1e-5f);   // MIRRORED_REPEAT: 2 - 1.375 = 0.625, texel 2
  EXPECT_NEAR(albedo_at(33648, -0.125f), 0.25f, 1e-5f);  // MIRRORED_REPEAT: 0.125, texel 0
  EXPECT_NEAR(albedo_at(33648, 2.125f), 0.25f, 1e-5f);   // MIRRORED_REPEAT: a period of 2
  const std::string error = load_error(triangle_gltf(dir, R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})",
                                                     R"([{"source": 0, "sampler": 0}])", R"([{"uri": "ramp.exr"}])",
                                                     R"([{"wrapT": 1234}])"));
  EXPECT_NE(error.find("tri.gltf: sampler 0: unknown wrapT 1234 (10497 REPEAT, 33071 CLAMP_TO_EDGE or 33648 MIRRORED_REPEAT)"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace icr
