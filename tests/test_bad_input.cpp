/*
 * test_bad_input.cpp: bad input to the icrender command. Each row of the table writes a few
 * files into a fresh folder, runs `icrender render ...` (in-process, through the CLI's library
 * entry point; eight rows also through the real executable) and checks the rule for bad input: a
 * non-zero exit that is not a signal, exactly one output line "icrender: error: ..." naming the
 * culprit (file, line, field or option), and nothing written (no image, no --stats file, no
 * temporary file: the folder holds exactly what the row put there).
 * Rows that are not errors follow: degenerate triangles are skipped and counted, a scene
 * without light renders black with a warning, lights that cannot reach the scene are warned
 * about, and unsupported MTL terms are noted with the materials that use them.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "film/film.h"
#include "film/image_io.h"
#include "cli_support.h"
#include "support.h"

namespace {
namespace fs = std::filesystem;
using icr::test::CliResult;
using icr::test::run_cli;
using icr::test::run_cli_in_process;
using icr::test::TempDir;

using Files = std::vector<std::pair<std::string, std::string>>;

const std::string kFolder = "<folder>";  // file contents that make a folder instead of a file

// A valid floor quad (normal +y) and a scene around it, lit by a quad facing down.
const std::string kQuadVertices = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n";
const std::string kGoodObj = kQuadVertices + "f 1 3 2\nf 1 4 3\n";
const std::string kCamera = R"("eye": [0,1,3], "look_at": [0,1,0], "fov": 40, "width": 64, "height": 48)";
const std::string kMeshes = R"("meshes": [{"file": "m.obj"}])";
const std::string kLight =
    R"("quad_lights": [{"corner": [-0.5,1.9,-0.5], "edge_u": [1,0,0], "edge_v": [0,0,1], "radiance": [10,10,10]}])";

std::string scene(const std::string& camera_fields = kCamera, const std::string& rest = kMeshes + ", " + kLight) {
  return "{\"camera\": {" + camera_fields + "}, " + rest + "}\n";
}
// The good scene with the camera's field `key` given `value` instead.
std::string camera_with(const std::string& key, const std::string& value) {
  std::string fields = kCamera;
  const std::string quoted = "\"" + key + "\": ";
  const auto at = fields.find(quoted);
  if (at == std::string::npos) return scene(fields + ", " + quoted + value);
  const auto begin = at + quoted.size();
  auto end = begin;
  for (int depth = 0; end < fields.size() && (depth > 0 || (fields[end] != ',')); ++end) {
    if (fields[end] == '[') ++depth;
    if (fields[end] == ']') --depth;
  }
  return scene(fields.substr(0, begin) + value + fields.substr(end));
}
std::string camera_without(const std::string& key) {
  std::string fields = kCamera;
  const auto at = fields.find("\"" + key + "\": ");
  auto end = fields.find(", \"", at);
  fields.erase(at, end == std::string::npos ? std::string::npos : end + 2 - at);
  return scene(fields);
}
// An OBJ with material library `mtl` whose faces use material `use`.
std::string obj_with_material(const std::string& mtl, const std::string& use) {
  return "mtllib " + mtl + "\n" + kQuadVertices + "vt 0 0\nvt 1 0\nvt 1 1\nusemtl " + use +
         "\nf 1/1 3/3 2/2\nf 1/1 4/3 3/3\n";
}

// An MTL of materials `names`, each with the texture of the same index.
std::string materials_with_textures(const std::vector<std::string>& names, const std::vector<std::string>& textures) {
  std::string mtl;
  for (size_t i = 0; i < names.size(); ++i) mtl += "newmtl " + names[i] + "\nKd 0.8 0.8 0.8\nmap_Kd " + textures[i] + "\n";
  return mtl;
}

// --- PNG files made in code: a small valid one, and the same cut short. ---

uint32_t crc32(const std::string& bytes) {
  uint32_t crc = 0xffffffffu;
  for (const unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}
std::string be32(uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}
std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(uint32_t(data.size())) + type + data + be32(crc32(type + data));
}
// A PNG header claiming a huge RGBA image, followed by a few bytes of nonsense data.
std::string huge_png_header() {
  const std::string ihdr = be32(30000) + be32(30000) + std::string{8, 6, 0, 0, 0};
  return "\x89PNG\r\n\x1a\n" + png_chunk("IHDR", ihdr) + png_chunk("IDAT", "garbage") + png_chunk("IEND", "");
}
// A 128x128 noise PNG written with the renderer's own writer, cut to half its length.
std::string truncated_png() {
  TempDir dir;
  icr::Film film(128, 128);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  for (auto& p : film.pixels) p = icr::Vec3(u(rng), u(rng), u(rng));
  const auto path = dir.path() / "noise.png";
  icr::write_image(path, film);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string png = bytes.str();
  return png.substr(0, png.size() / 2);
}
std::string garbage_bytes() {
  std::string bytes;
  std::mt19937 rng(3);
  for (int i = 0; i < 600; ++i) bytes.push_back(char(rng() & 0xff));
  return bytes;
}

// --- Irradiance-cache files (--cache-in) made in code ---

uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char b : bytes) h = (h ^ b) * 0x100000001b3ull;
  return h;
}
template <class T>
std::string raw(T value) {
  return std::string(reinterpret_cast<const char*>(&value), sizeof value);
}
// magic, version, scene fingerprint, record count, `body`, then the checksum (or `bad_sum`).
std::string cache_file(uint32_t version, uint64_t fingerprint, uint64_t count, const std::string& body,
                       bool bad_sum = false) {
  const std::string head = std::string("ICRCACHE") + raw(version) + raw(fingerprint) + raw(count) + body;
  return head + raw(fnv1a(head) + (bad_sum ? 1 : 0));
}

// --- glTF files made in code: the floor quad under a camera, and ways to break it ---

// Its buffer: 4 positions (floats) then 6 indices (unsigned shorts); `nan` puts a NaN in the first.
std::string gltf_bin(bool nan = false) {
  float positions[] = {-1, 0, -1, -1, 0, 1, 1, 0, 1, 1, 0, -1};
  if (nan) positions[0] = std::nanf("");
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string bin(reinterpret_cast<const char*>(positions), sizeof positions);
  return bin.append(reinterpret_cast<const char*>(indices), sizeof indices);
}
// Its JSON with `edit` applied; the buffer is m.bin (or, for a .glb, its BIN chunk).
std::string gltf_json(const std::function<void(nlohmann::json&)>& edit = nullptr, bool glb = false) {
  nlohmann::json j = nlohmann::json::parse(R"({"asset": {"version": "2.0"}, "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 1, 3]}],
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "aspectRatio": 1.5}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "materials": [{"name": "floor", "emissiveFactor": [1, 1, 1]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "buffers": [{"uri": "m.bin", "byteLength": 60}]})");
  if (glb) j["buffers"][0].erase("uri");
  if (edit) edit(j);
  return j.dump();
}
std::string le32(uint32_t v) { return {char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; }
std::string glb_file() {
  std::string json = gltf_json(nullptr, true);
  json.append((4 - json.size() % 4) % 4, ' ');
  const std::string bin = gltf_bin();
  const std::string body = le32(uint32_t(json.size())) + "JSON" + json + le32(uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
  return "glTF" + le32(2) + le32(uint32_t(12 + body.size())) + body;
}
const std::string kGltfArgs = "render {d}/m.gltf -o {d}/out.png --stats {d}/stats.json";
Files gltf_with(const std::function<void(nlohmann::json&)>& edit, const std::string& bin = gltf_bin()) {
  return {{"m.gltf", gltf_json(edit)}, {"m.bin", bin}};
}

struct Case {
  std::string name;
  Files files;         // written over the defaults (scene.json and m.obj, both good)
  std::string args;    // "{d}" stands for the folder; empty for the default command line
  std::string extra;   // appended to the command line
  std::string expect;  // a substring of the error line ("{d}" stands for the folder)
};

const std::string kDefaultArgs = "render {d}/scene.json -o {d}/out.png --stats {d}/stats.json";

std::vector<Case> cases() {
  const std::string c = kCamera;
  return {
      // --- The scene file itself ---
      {"scene_missing", {}, "render {d}/nope.json -o {d}/out.png --stats {d}/stats.json", "", "nope.json: scene file not found"},
      {"scene_is_folder", {{"scene.json", kFolder}}, "", "", "scene.json: is a folder"},
      {"scene_in_missing_folder", {}, "render {d}/nodir/scene.json -o {d}/out.png", "", "nodir/scene.json"},
      {"malformed_json", {{"scene.json", "{\n  \"camera\": {\n    \"eye\": [0,1,3]\n    \"fov\": 40\n  }\n}\n"}}, "", "",
       "scene.json: malformed JSON at line 4"},
      {"trailing_comma", {{"scene.json", "{\"camera\": {" + c + "},\n" + kMeshes + ",\n}\n"}}, "", "", "malformed JSON at line 3"},
      {"empty_scene_file", {{"scene.json", ""}}, "", "", "scene.json: malformed JSON"},
      {"scene_not_an_object", {{"scene.json", "[1, 2]"}}, "", "", "scene.json: top level: expected an object"},
      {"binary_scene", {{"scene.json", garbage_bytes()}}, "", "", "scene.json: malformed JSON"},
      // --- Required fields ---
      {"missing_camera", {{"scene.json", "{" + kMeshes + ", " + kLight + "}"}}, "", "", "scene.json: camera: required field is missing"},
      {"missing_camera_eye", {{"scene.json", camera_without("eye")}}, "", "", "scene.json: camera.eye: required field is missing"},
      {"missing_camera_look_at", {{"scene.json", camera_without("look_at")}}, "", "", "camera.look_at: required field is missing"},
      {"missing_camera_fov", {{"scene.json", camera_without("fov")}}, "", "", "camera.fov: required field is missing"},
      {"missing_meshes", {{"scene.json", scene(c, kLight)}}, "", "", "scene.json: meshes: required field is missing"},
      {"missing_mesh_file", {{"scene.json", scene(c, R"("meshes": [{"transform": {}}])")}}, "", "", "meshes[0].file: required field is missing"},
      {"empty_meshes", {{"scene.json", scene(c, R"("meshes": [])")}}, "", "", "meshes: expected a non-empty array"},
      // --- Wrong types ---
      {"string_for_number", {{"scene.json", camera_with("fov", "\"wide\"")}}, "", "", "camera.fov: expected a number"},
      {"number_for_array", {{"scene.json", camera_with("eye", "5")}}, "", "", "camera.eye: expected an array of 3 numbers"},
      {"vec3_of_two", {{"scene.json", camera_with("look_at", "[0, 1]")}}, "", "", "camera.look_at: expected an array of 3 numbers"},
      {"string_in_vec3", {{"scene.json", camera_with("eye", "[0, \"1\", 3]")}}, "", "", "camera.eye[1]: expected a number"},
      {"float_for_width", {{"scene.json", camera_with("width", "64.5")}}, "", "", "camera.width: expected an integer"},
      {"number_for_file", {{"scene.json", scene(c, R"("meshes": [{"file": 3}])")}}, "", "", "meshes[0].file: expected a string"},
      {"object_for_meshes", {{"scene.json", scene(c, R"("meshes": {"file": "m.obj"})")}}, "", "", "meshes: expected a non-empty array"},
      // --- Unknown and duplicate fields ---
      {"unknown_top_level", {{"scene.json", scene(c, kMeshes + ", " + kLight + R"(, "frobs": 1)")}}, "", "",
       R"(top level: unknown field "frobs" (valid fields here: camera, meshes, quad_lights, camera_path, sun, sky, render))"},
      {"unknown_in_camera", {{"scene.json", camera_with("zoom", "2")}}, "", "",
       R"(camera: unknown field "zoom" (valid fields here: eye, look_at, up, fov, width, height))"},
      {"unknown_in_mesh", {{"scene.json", scene(c, R"("meshes": [{"file": "m.obj", "scale": 2}])")}}, "", "",
       R"(meshes[0]: unknown field "scale" (valid fields here: file, transform, default_kd))"},
      {"unknown_in_light", {{"scene.json", scene(c, kMeshes + R"(, "quad_lights": [{"corner": [0,1,0], "edge_u": [1,0,0], "edge_v": [0,0,1], "radiance": [1,1,1], "power": 5}])")}},
       "", "", R"(quad_lights[0]: unknown field "power")"},
      // A misspelt field is named with the field it probably means, before the field it leaves
      // missing (look_at, fov, meshes, radiance are required), at its line and column.
      {"misspelt_look_at", {{"scene.json", scene(R"("eye": [0,1,3], "lookat": [0,1,0], "fov": 40)")}}, "", "",
       R"(scene.json: line 1, column 29: camera: unknown field "lookat" (did you mean "look_at"?))"},
      {"misspelt_look_at_multiline", {{"scene.json", "{\n  \"camera\": {\n    \"eye\": [0,1,3], \"lookat\": [0,1,0], \"fov\": 40\n  },\n  " + kMeshes + "\n}\n"}}, "", "",
       R"(scene.json: line 3, column 21: camera: unknown field "lookat" (did you mean "look_at"?))"},
      {"misspelt_fov", {{"scene.json", scene(R"("eye": [0,1,3], "look_at": [0,1,0], "fov_deg": 40)")}}, "", "",
       R"(camera: unknown field "fov_deg" (did you mean "fov"?))"},
      {"misspelt_two_fields", {{"scene.json", scene(R"("eye": [0,1,3], "lookat": [0,1,0], "fov_deg": 40)")}}, "", "",
       R"(camera: unknown field "lookat" (did you mean "look_at"?); also unknown: "fov_deg" (did you mean "fov"?))"},
      {"unknown_many", {{"scene.json", camera_with("a1", R"(1, "a2": 2, "a3": 3, "a4": 4, "a5": 5, "a6": 6, "a7": 7)")}}, "", "",
       R"(camera: unknown field "a1" (valid fields here: eye, look_at, up, fov, width, height); also unknown: "a2", "a3", "a4", "a5" and 2 more)"},
      {"misspelt_meshes", {{"scene.json", scene(c, R"("mesh": [{"file": "m.obj"}], )" + kLight)}}, "", "",
       R"(top level: unknown field "mesh" (did you mean "meshes"?))"},
      {"misspelt_radiance", {{"scene.json", scene(c, kMeshes + R"(, "quad_lights": [{"corner": [0,1,0], "edge_u": [1,0,0], "edge_v": [0,0,1], "radiace": [1,1,1]}])")}},
       "", "", R"(quad_lights[0]: unknown field "radiace" (did you mean "radiance"?))"},
      {"misspelt_sky_radiance", {{"scene.json", scene(c, kMeshes + R"(, "sky": {"radiance_rgb": [1,1,1]})")}}, "", "",
       R"(sky: unknown field "radiance_rgb" (did you mean "radiance"?))"},
      {"misspelt_sun_direction", {{"scene.json", scene(c, kMeshes + R"(, "sun": {"direciton": [0,1,0], "radiance": [1,1,1]})")}}, "", "",
       R"(sun: unknown field "direciton" (did you mean "direction"?))"},
      {"misspelt_render_field", {{"scene.json", scene(c, kMeshes + R"(, "render": {"bounce": 2})")}}, "", "",
       R"(render: unknown field "bounce" (did you mean "bounces"?))"},
      {"unknown_error_metric_in_scene", {{"scene.json", scene(c, kMeshes + R"(, "render": {"error_metric": "split-sphere"})")}}, "", "",
       "render.error_metric: unknown error metric 'split-sphere' (expected ward or hessian)"},
      {"error_metric_not_text", {{"scene.json", scene(c, kMeshes + R"(, "render": {"error_metric": 2})")}}, "", "",
       "render.error_metric"},
      {"accuracy_zero_in_scene", {{"scene.json", scene(c, kMeshes + R"(, "render": {"accuracy": 0})")}}, "", "",
       "render.accuracy: must be in (0, 2]"},
      {"duplicate_field", {{"scene.json", scene(c + R"(, "fov": 50)")}}, "", "", "camera.fov: duplicate field"},
      {"duplicate_field_place", {{"scene.json", "{\"camera\": {\"fov\": 40,\n  \"fov\": 50}}"}}, "", "",
       "scene.json: line 2, column 3: camera.fov: duplicate field"},
      // --- Numbers that overflow ---
      {"overflow_fov", {{"scene.json", camera_with("fov", "1e999")}}, "", "", "camera.fov: number '1e999' is out of range"},
      {"overflow_in_vec3", {{"scene.json", camera_with("eye", "[0, -1e999, 3]")}}, "", "", "camera.eye[1]: number"},
      {"overflow_float", {{"scene.json", camera_with("eye", "[0, 1e38, 3]")}}, "", "", "camera.eye[1]: number out of range"},
      {"overflow_integer", {{"scene.json", camera_with("width", "123456789012345678901234567890")}}, "", "", "camera.width"},
      {"huge_unsigned_width", {{"scene.json", camera_with("width", "18446744073709551615")}}, "", "", "camera.width: integer out of range"},
      // --- Image size and field of view ---
      {"width_zero", {{"scene.json", camera_with("width", "0")}}, "", "", "camera.width: must be in [1, 16384]"},
      {"height_negative", {{"scene.json", camera_with("height", "-5")}}, "", "", "camera.height: must be in [1, 16384]"},
      {"width_absurd", {{"scene.json", camera_with("width", "100000")}}, "", "", "camera.width: must be in [1, 16384]"},
      {"cli_width_zero", {}, "", "--width 0", "--width: 0 is out of range"},
      {"cli_width_absurd", {}, "", "--width 1000000", "--width: 1000000 is out of range"},
      {"cli_height_text", {}, "", "--height tall", "--height: 'tall' is not an integer"},
      {"fov_zero", {{"scene.json", camera_with("fov", "0")}}, "", "", "camera.fov: field of view must be in (0, 180)"},
      {"fov_180", {{"scene.json", camera_with("fov", "180")}}, "", "", "camera.fov: field of view must be in (0, 180)"},
      {"fov_negative", {{"scene.json", camera_with("fov", "-10")}}, "", "", "camera.fov: field of view must be in (0, 180)"},
      {"fov_200_as_written", {{"scene.json", camera_with("fov", "200")}}, "", "", "camera.fov: field of view must be in (0, 180) degrees, got 200"},
      {"fov_fraction_as_written", {{"scene.json", camera_with("fov", "180.5")}}, "", "", "degrees, got 180.5"},
      // --- Quad lights ---
      {"quad_zero_edge_v", {{"scene.json", scene(c, kMeshes + R"(, "quad_lights": [{"corner": [0,1,0], "edge_u": [1,0,0], "edge_v": [0,0,0], "radiance": [1,1,1]}])")}},
       "", "", "quad_lights[0].edge_v: is the zero vector, so the quad has no area"},
      {"quad_zero_edge_u", {{"scene.json", scene(c, kMeshes + R"(, "quad_lights": [{"corner": [0,1,0], "edge_u": [0,0,0], "edge_v": [0,0,1], "radiance": [1,1,1]}])")}},
       "", "", "quad_lights[0].edge_u: is the zero vector, so the quad has no area"},
      {"quad_both_edges_zero", {{"scene.json", scene(c, kMeshes + R"(, "quad_lights": [{"corner": [0,1,0], "edge_u": [0,0,0], "edge_v": [0,0,0], "radiance": [1,1,1]}])")}},
       "", "", "quad_lights[0]: edge_u and edge_v are both zero, so the quad has no area"},
      {"quad_parallel_edges", {{"scene.json", scene(c, kMeshes + R"(, "quad_lights": [{"corner": [0,1,0], "edge_u": [1,0,1], "edge_v": [-2,0,-2], "radiance": [1,1,1]}])")}},
       "", "", "quad_lights[0]: edge_u and edge_v are parallel, so the quad has no area"},
      {"eye_is_look_at", {{"scene.json", camera_with("look_at", "[0,1,3]")}}, "", "", "camera.look_at: eye and look_at coincide"},
      // --- Meshes ---
      {"mesh_missing", {{"scene.json", scene(c, R"("meshes": [{"file": "nope.obj"}], )" + kLight)}}, "", "", "meshes[0].file: 'nope.obj' not found"},
      // An absolute path is not searched for: the message says why it names no file, and
      // suggests a tail of it that the search path finds (here m.obj beside the scene file).
      {"mesh_absolute_missing", {{"scene.json", scene(c, R"("meshes": [{"file": "/nonexistent-icrender/zz.obj"}], )" + kLight)}}, "", "",
       "meshes[0].file: '/nonexistent-icrender/zz.obj' not found (an absolute path is used as given: / has no "
       "nonexistent-icrender); to have it searched for, give it relative to a folder of the asset search path ("},
      {"mesh_absolute_missing_hint", {{"scene.json", scene(c, R"("meshes": [{"file": "/nonexistent-icrender/m.obj"}], )" + kLight)}}, "", "",
       "meshes[0].file: '/nonexistent-icrender/m.obj' not found (an absolute path is used as given: / has no "
       "nonexistent-icrender); did you mean 'm.obj' (found in "},
      {"mesh_absolute_missing_add_folder", {{"scene.json", scene(c, R"("meshes": [{"file": "/nonexistent-icrender/zz.obj"}], )" + kLight)}}, "", "",
       "and add a folder with --assets or ICRENDER_ASSETS"},
      {"mesh_is_folder", {{"m.obj", kFolder}}, "", "", "meshes[0].file: 'm.obj' not found"},
      {"mtllib_missing", {{"m.obj", obj_with_material("nope.mtl", "white")}}, "", "", "nope.mtl"},
      {"mtllib_is_folder", {{"m.obj", obj_with_material("lib.mtl", "white")}, {"lib.mtl", kFolder}}, "", "", "lib.mtl: material library is a folder"},
      {"usemtl_unknown", {{"m.obj", obj_with_material("m.mtl", "zzz")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\n"}}, "", "", "m.obj: material [ 'zzz' ] not found"},
      {"mtl_nan_kd", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd nan 0.8 0.8\n"}}, "", "", "m.mtl: line 2: Kd: 'nan'"},
      {"mtl_ni_zero", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.1 0.1 0.1\nNi 0\nillum 7\n"}}, "", "",
       "m.mtl: line 3: Ni: the index of refraction must be > 0, got 0 (material 'white')"},
      {"mtl_ni_negative", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nNi -1.5\nillum 4\n"}}, "", "",
       "m.mtl: line 2: Ni: the index of refraction must be > 0, got -1.5 (material 'white')"},
      {"mtl_ni_nan", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nNi nan\nillum 7\n"}}, "", "",
       "m.mtl: line 2: Ni: 'nan' is not a finite number (material 'white')"},
      {"mtl_ni_inf", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nNi inf\n"}}, "", "",
       "m.mtl: line 2: Ni: 'inf' is not a finite number (material 'white')"},
      {"mtl_ks_text", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKs shiny\n"}}, "", "",
       "m.mtl: line 2: Ks: 'shiny' is not a number (material 'white')"},
      {"mtl_ns_negative", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKs 0.5 0.5 0.5\nNs -3\n"}}, "", "",
       "m.mtl: line 3: Ns: the Phong exponent must be >= 0, got -3 (material 'white')"},
      {"map_d_missing", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\nmap_d holes.png\n"}}, "", "",
       "texture not found in"},
      {"map_d_not_an_image", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\nmap_d bad.png\n"}, {"bad.png", garbage_bytes()}},
       "", "", "m.obj: material 'white': map_d: cannot read texture"},
      {"texture_missing", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\nmap_Kd nope.png\n"}}, "", "",
       "{d}/m.obj: texture not found in {d}: nope.png (material 'white')"},
      // Every missing texture in one message, grouped by OBJ, each with the materials naming it.
      {"textures_missing_several", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", materials_with_textures({"white", "red", "blue", "green"}, {"a.png", "b.png", "c.png", "c.png"})}},
       "", "", "{d}/m.obj: 3 textures not found in {d}: a.png (material 'white'), b.png (material 'red'), c.png (materials 'blue', 'green')"},
      {"textures_missing_in_two_meshes",
       {{"scene.json", scene(c, R"("meshes": [{"file": "m.obj"}, {"file": "e.obj"}], )" + kLight)},
        {"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", materials_with_textures({"white", "red"}, {"a.png", "b.png"})},
        {"e.obj", obj_with_material("e.mtl", "grey")}, {"e.mtl", materials_with_textures({"grey"}, {"sub/d.png"})}},
       "", "", "{d}/m.obj: 2 textures not found in {d}: a.png (material 'white'), b.png (material 'red'); "
               "{d}/e.obj: texture not found in {d}: sub/d.png (material 'grey')"},
      {"textures_missing_many", {{"m.obj", obj_with_material("m.mtl", "m0")}, {"m.mtl", materials_with_textures(
           {"m0", "m1", "m2", "m3", "m4", "m5", "m6", "m7", "m8", "m9", "m10", "m11"},
           {"t0.png", "t1.png", "t2.png", "t3.png", "t4.png", "t5.png", "t6.png", "t7.png", "t8.png", "t9.png", "t10.png", "t11.png"})}},
       "", "", "{d}/m.obj: 12 textures not found in {d}: t0.png (material 'm0'), t1.png (material 'm1'), "},
      {"textures_missing_many_count", {{"m.obj", obj_with_material("m.mtl", "m0")}, {"m.mtl", materials_with_textures(
           {"m0", "m1", "m2", "m3", "m4", "m5", "m6", "m7", "m8", "m9", "m10", "m11"},
           {"t0.png", "t1.png", "t2.png", "t3.png", "t4.png", "t5.png", "t6.png", "t7.png", "t8.png", "t9.png", "t10.png", "t11.png"})}},
       "", "", "t9.png (material 'm9'), and 2 more"},
      {"texture_not_an_image", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\nmap_Kd bad.png\n"}, {"bad.png", garbage_bytes()}},
       "", "", "cannot read texture"},
      {"texture_truncated", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\nmap_Kd cut.png\n"}, {"cut.png", truncated_png()}},
       "", "", "cut.png"},
      {"texture_absurd_size", {{"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", "newmtl white\nKd 0.8 0.8 0.8\nmap_Kd huge.png\n"}, {"huge.png", huge_png_header()}},
       "", "", "huge.png has an unusable size (30000x30000"},
      {"face_index_out_of_range", {{"m.obj", kQuadVertices + "f 1 3 2\nf 1 4 9\n"}}, "", "", "m.obj: line 6: face references vertex 9 but the file has only 4"},
      {"face_negative_index_out_of_range", {{"m.obj", kQuadVertices + "f -1 -2 -9\n"}}, "", "", "m.obj: line 5: face vertex -9"},
      {"face_index_zero", {{"m.obj", kQuadVertices + "f 0 1 2\n"}}, "", "", "m.obj: line 5: bad face vertex '0'"},
      {"face_of_two_vertices", {{"m.obj", kQuadVertices + "f 1 3 2\nf 1 2\n"}}, "", "", "m.obj: line 6: a face needs at least 3 vertices"},
      {"face_normal_out_of_range", {{"m.obj", kQuadVertices + "vn 0 1 0\nf 1//1 3//1 2//7\n"}}, "", "", "m.obj"},
      {"vertex_nan", {{"m.obj", "v nan 0 -1\n" + kQuadVertices.substr(kQuadVertices.find('\n') + 1) + "f 1 3 2\n"}}, "", "",
       "m.obj: line 1: vertex coordinate 'nan' is not a finite number"},
      {"vertex_inf", {{"m.obj", kQuadVertices + "v 0 inf 0\nf 1 3 2\n"}}, "", "", "m.obj: line 5: vertex coordinate 'inf' is not a finite number"},
      {"vertex_overflow", {{"m.obj", kQuadVertices + "v 0 0 1e999\nf 1 3 2\n"}}, "", "", "m.obj: line 5: vertex coordinate '1e999'"},
      {"vertex_not_a_number", {{"m.obj", kQuadVertices + "v 0 abc 0\nf 1 3 2\n"}}, "", "", "m.obj: line 5: vertex coordinate 'abc' is not a number"},
      {"vertex_two_coordinates", {{"m.obj", kQuadVertices + "v 0 1\nf 1 3 2\n"}}, "", "", "m.obj: line 5: a vertex needs 3 coordinates"},
      {"obj_empty", {{"m.obj", ""}}, "", "", "m.obj: empty mesh"},
      {"obj_only_comments", {{"m.obj", "# exported by nothing\n\n# still nothing\n"}}, "", "", "m.obj: empty mesh"},
      {"obj_vertices_no_faces", {{"m.obj", kQuadVertices + "l 1 2\n"}}, "", "", "m.obj: empty mesh"},
      {"obj_only_degenerate", {{"m.obj", kQuadVertices + "f 1 1 2\nf 3 3 3\n"}}, "", "", "m.obj: empty mesh: no usable triangles (2 degenerate"},
      {"second_mesh_empty", {{"scene.json", scene(c, R"("meshes": [{"file": "m.obj"}, {"file": "e.obj"}], )" + kLight)}, {"e.obj", "# nothing\n"}},
       "", "", "e.obj: empty mesh"},
      // --- Command-line options ---
      {"threads_zero", {}, "", "--threads 0", "--threads: 0 is out of range"},
      // --- Saved irradiance caches (--cache-in) ---
      {"cache_file_missing", {}, "", "--cache-in {d}/none.cache", "none.cache: file not found"},
      {"cache_file_foreign", {{"c.cache", "this is not a cache"}}, "", "--cache-in {d}/c.cache", "not an icrender cache file"},
      {"cache_file_other_version", {{"c.cache", cache_file(99, 1, 0, "")}}, "", "--cache-in {d}/c.cache",
       "cache file version 99"},
      {"cache_file_truncated", {{"c.cache", cache_file(1, 1, 5, std::string(40, 'x'))}}, "", "--cache-in {d}/c.cache",
       "truncated"},
      {"cache_file_corrupt", {{"c.cache", cache_file(1, 1, 0, "", true)}}, "", "--cache-in {d}/c.cache",
       "checksum mismatch"},
      {"cache_file_other_scene", {{"c.cache", cache_file(1, 1234, 0, "")}}, "", "--cache-in {d}/c.cache",
       "computed for another scene"},
      {"cache_out_in_missing_folder", {}, "", "--cache-out {d}/nodir/c.cache", "--cache-out"},
      // --- The cache's memory cap ---
      {"cache_memory_cap", {}, "", "--cache-mb 1 --width 400 --height 300 --min-spacing 0.01 --max-spacing 0.02",
       "memory cap"},
      {"threads_text", {}, "", "--threads abc", "--threads: 'abc' is not an integer"},
      {"threads_huge", {}, "", "--threads 99999999999999999999", "--threads"},
      {"cache_unknown", {}, "", "--cache xyz", "--cache"},
      {"gi_unknown", {}, "", "--gi xyz", "--gi"},
      {"accuracy_nan", {}, "", "--accuracy nan", "--accuracy: 'nan' is not a finite number"},
      {"accuracy_negative", {}, "", "--accuracy -1", "--accuracy: -1 is out of range"},
      {"error_metric_unknown", {}, "", "--error-metric split-sphere", "--error-metric: split-sphere not in {ward,hessian}"},
      {"error_metric_missing_value", {}, "", "--error-metric", "--error-metric"},
      {"lookups_unknown", {}, "", "--lookups octree", "--lookups: octree not in {walk,sample,pixel}"},
      {"lookups_missing_value", {}, "", "--lookups", "--lookups"},
      {"lookups_and_walk_lookups", {}, "", "--lookups pixel --walk-lookups", "excludes"},
      {"spp_zero", {}, "", "--spp 0", "--spp: 0 is out of range"},
      {"spp_missing_value", {}, "", "--spp", "--spp"},
      {"noise_threshold_text", {}, "", "--noise-threshold abc", "--noise-threshold: 'abc' is not a number"},
      {"noise_threshold_negative", {}, "", "--noise-threshold -0.1", "--noise-threshold: -0.1 is out of range"},
      {"noise_threshold_above_one", {}, "", "--noise-threshold 2", "--noise-threshold: 2 is out of range"},
      {"noise_threshold_nan", {}, "", "--noise-threshold nan", "--noise-threshold: 'nan' is not a finite number"},
      {"unknown_option", {}, "", "--frobnicate", "--frobnicate"},
      {"unknown_command", {}, "frobnicate {d}/scene.json -o {d}/out.png", "", "unknown command 'frobnicate'"},
      {"no_output", {}, "render {d}/scene.json --stats {d}/stats.json", "", "--output is required"},
      {"spacing_inverted", {}, "", "--min-spacing 50 --max-spacing 10", "--min-spacing/--max-spacing"},
      {"tra_with_threads", {}, "", "--cache tra --threads 2", "--cache tra"},
      {"deterministic_and_free", {}, "", "--deterministic --free", "--deterministic excludes --free"},
      {"output_jpg", {}, "render {d}/scene.json -o {d}/out.jpg --stats {d}/stats.json", "", "out.jpg: unsupported image format '.jpg'"},
      {"output_txt", {}, "render {d}/scene.json -o {d}/out.txt --stats {d}/stats.json", "", "out.txt: unsupported image format '.txt'"},
      {"output_no_extension", {}, "render {d}/scene.json -o {d}/out --stats {d}/stats.json", "", "unsupported image format"},
      {"output_folder_missing", {}, "render {d}/scene.json -o {d}/nodir/out.png --stats {d}/stats.json", "", "nodir does not exist"},
      {"output_is_folder", {{"out.png", kFolder}}, "", "", "out.png: exists and is not a regular file"},
      {"stats_folder_missing", {}, "render {d}/scene.json -o {d}/out.png --stats {d}/nodir/stats.json", "", "--stats"},
      {"stats_is_output", {}, "render {d}/scene.json -o {d}/out.png --stats {d}/out.png", "", "--stats"},
      // --- glTF ---
      {"gltf_glb_truncated", {{"m.glb", glb_file().substr(0, 70)}}, "render {d}/m.glb -o {d}/out.png", "", "m.glb: malformed glTF"},
      {"gltf_buffer_shorter_than_views", gltf_with([](nlohmann::json& j) { j["bufferViews"][1]["byteLength"] = 40; }), kGltfArgs, "",
       "m.gltf: bufferView 1 (mesh 0 primitive 0 indices) reaches byte 88 of buffer 0, which holds only 60 bytes"},
      {"gltf_accessor_past_its_buffer", gltf_with([](nlohmann::json& j) { j["accessors"][0]["count"] = 40; }), kGltfArgs, "",
       "m.gltf: accessor 0 (mesh 0 primitive 0 POSITION): 40 elements from byte 0 reach past bufferView 0"},
      {"gltf_missing_image", gltf_with([](nlohmann::json& j) {
         j["images"] = nlohmann::json::parse(R"([{"uri": "nope.png"}])");
         j["textures"] = nlohmann::json::parse(R"([{"source": 0}])");
         j["materials"][0]["pbrMetallicRoughness"] = nlohmann::json::parse(R"({"baseColorTexture": {"index": 0}})");
       }), kGltfArgs, "", "m.gltf: texture not found in {d}: nope.png (material 'floor')"},
      {"gltf_unknown_required_extension", gltf_with([](nlohmann::json& j) {
         j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
         j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
       }), kGltfArgs, "", "m.gltf: requires the glTF extension KHR_draco_mesh_compression"},
      {"gltf_nan_position", gltf_with(nullptr, gltf_bin(true)), kGltfArgs, "",
       "m.gltf: mesh 0 primitive 0: POSITION (accessor 0) element 0 is not finite"},
      {"gltf_index_past_vertices", gltf_with(nullptr, gltf_bin().substr(0, 48) + std::string("\0\0\1\0\7\0\0\0\2\0\3\0", 12)), kGltfArgs, "",
       "m.gltf: mesh 0 primitive 0: index 7 at element 2 is past its 4 vertices"},
      {"gltf_no_camera", gltf_with([](nlohmann::json& j) { j["scenes"][0]["nodes"] = {0}; }), kGltfArgs, "",
       "m.gltf: the default scene has no camera"},
      {"gltf_unknown_camera", gltf_with(nullptr), kGltfArgs, "--camera top", "--camera top: {d}/m.gltf has no camera of that name"},
      {"gltf_not_json", {{"m.gltf", "{\"asset\": "}}, kGltfArgs, "", "m.gltf: malformed glTF"},
      {"camera_for_scene_file", {}, "", "--camera top", "--camera top: names a camera of a glTF file"},
  };
}

std::string substitute(std::string text, const std::string& dir) {
  for (size_t at; (at = text.find("{d}")) != std::string::npos;) text.replace(at, 3, dir);
  return text;
}

void write_files(const TempDir& dir, const Files& files) {
  for (const auto& [name, text] : files) {
    std::error_code ec;
    fs::remove_all(dir.path() / name, ec);
    if (text == kFolder) fs::create_directories(dir.path() / name / "inside");
    else dir.write(name, text);
  }
}

// Every path under `dir`, relative, folders included.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(entry.path(), dir).string());
  return names;
}

using Runner = CliResult (*)(const std::string& args);

void check_refused(const Case& row, Runner run) {
  TempDir dir;
  write_files(dir, {{"scene.json", scene()}, {"m.obj", kGoodObj}});
  write_files(dir, row.files);
  const auto before = listing(dir.path());
  const std::string args = substitute((row.args.empty() ? kDefaultArgs : row.args) + " " + row.extra, dir.path().string());
  const auto result = run(args);
  SCOPED_TRACE("icrender " + args + "\n--- output:\n" + result.output);

  EXPECT_NE(result.exit_code, 0);
  EXPECT_LT(result.exit_code, 128) << "killed by a signal";
  std::string line = result.output;
  ASSERT_FALSE(line.empty()) << "no message";
  EXPECT_EQ(line.back(), '\n');
  if (line.back() == '\n') line.pop_back();
  EXPECT_EQ(line.find('\n'), std::string::npos) << "more than one line";
  EXPECT_EQ(line.rfind("icrender: error: ", 0), 0u);
  const std::string expect = substitute(row.expect, dir.path().string());
  EXPECT_NE(line.find(expect), std::string::npos) << "expected the message to contain: " << expect;
  EXPECT_EQ(listing(dir.path()), before) << "something was written or removed";
}

// Every row in-process, through the CLI's library entry point: no process start-up per row.
class BadInput : public testing::TestWithParam<Case> {};
TEST_P(BadInput, OneLineErrorAndNothingWritten) { check_refused(GetParam(), run_cli_in_process); }
INSTANTIATE_TEST_SUITE_P(Table, BadInput, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

// A few rows of each kind through the real executable: its exit status and its streams.
std::vector<Case> executable_cases() {
  const std::set<std::string> names = {"malformed_json", "misspelt_look_at", "texture_missing", "vertex_nan",
                                       "cli_width_zero", "cli_height_text", "cache_file_corrupt", "cache_memory_cap"};
  std::vector<Case> out;
  for (const Case& c : cases())
    if (names.count(c.name)) out.push_back(c);
  return out;
}
class BadInputExecutable : public testing::TestWithParam<Case> {};
TEST_P(BadInputExecutable, OneLineErrorAndNothingWritten) { check_refused(GetParam(), run_cli); }
INSTANTIATE_TEST_SUITE_P(Rows, BadInputExecutable, testing::ValuesIn(executable_cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(BadInputExecutable, TheRowsAreThere) { EXPECT_EQ(executable_cases().size(), 8u); }

// --- Not errors ---

TEST(BadInputNotErrors, DegenerateTrianglesAreSkippedAndCounted) {
  TempDir dir;
  // Two good triangles; a face with two identical vertices, one with all three identical, and a
  // zero-area face of three distinct collinear vertices.
  const std::string obj = kQuadVertices + "v -1 0 0\nv 0 0 0\nv 1 0 0\n" +
                          "f 1 3 2\nf 1 4 3\nf 1 1 2\nf 3 3 3\nf 5 6 7\n";
  write_files(dir, {{"scene.json", scene()}, {"m.obj", obj}});
  const auto d = dir.path().string();
  const auto result = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out.png --stats " + d + "/stats.json --quiet");
  SCOPED_TRACE(result.output);
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out.png"));
  std::ifstream in(dir.path() / "stats.json");
  ASSERT_TRUE(in);
  const auto stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["scene"]["degenerate_skipped"].get<int>(), 3);
  EXPECT_EQ(stats["scene"]["triangles"].get<int>(), 2 + 2);  // two floor triangles, two for the light
  // Without --quiet the count is noted.
  const auto noisy = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out2.png");
  EXPECT_EQ(noisy.exit_code, 0);
  EXPECT_NE(noisy.output.find("skipped 3 degenerate triangles"), std::string::npos) << noisy.output;
}

// The lines of `output` that start with `prefix`.
std::vector<std::string> lines_starting(const std::string& output, const std::string& prefix) {
  std::vector<std::string> lines;
  std::stringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  return lines;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(BadInputNotErrors, NoLightGivesWarningAndBlackImage) {
  TempDir dir;
  write_files(dir, {{"scene.json", scene(kCamera, kMeshes)}, {"m.obj", kGoodObj}});
  const auto d = dir.path().string();
  const std::string warning = d + "/scene.json: the scene has no light; the image will be black";
  // --quiet silences the warning; --stats lists it.
  const auto quiet = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out.exr --quiet --stats " + d + "/stats.json");
  SCOPED_TRACE(quiet.output);
  ASSERT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "");
  EXPECT_EQ(read_json(dir.path() / "stats.json")["warnings"], nlohmann::json::array({warning}));
  ASSERT_TRUE(fs::is_regular_file(dir.path() / "out.exr"));
  const icr::Film film = icr::read_image(dir.path() / "out.exr");
  EXPECT_EQ(film.width, 64);
  EXPECT_EQ(film.height, 48);
  for (const auto& p : film.pixels) {
    ASSERT_EQ(p.x, 0.0f);
    ASSERT_EQ(p.y, 0.0f);
    ASSERT_EQ(p.z, 0.0f);
  }
  // Without --quiet it is one line on stderr.
  const auto noisy = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out2.exr");
  ASSERT_EQ(noisy.exit_code, 0) << noisy.output;
  EXPECT_EQ(lines_starting(noisy.output, "icrender: warning: "), std::vector<std::string>{"icrender: warning: " + warning})
      << noisy.output;
}

// Lights that cannot reach the scene render, with one warning line each before the render
// (once, however many frames), naming the light and why; --quiet silences them, --stats lists them.
TEST(BadInputNotErrors, LightsThatCannotReachTheSceneAreWarned) {
  TempDir dir;
  // quad_lights[0] faces down onto the floor (fine); [1] is the same quad with its edges swapped:
  // it faces up, away from the floor below it; [2] lies in the floor's plane. The sun's direction
  // points below the horizon.
  const std::string lights =
      R"("quad_lights": [{"corner": [-0.5,1.9,-0.5], "edge_u": [1,0,0], "edge_v": [0,0,1], "radiance": [10,10,10]},
                         {"corner": [-0.5,1.9,-0.5], "edge_u": [0,0,1], "edge_v": [1,0,0], "radiance": [10,10,10]},
                         {"corner": [-0.5,0,-0.5], "edge_u": [1,0,0], "edge_v": [0,0,1], "radiance": [10,10,10]}],
         "sun": {"direction": [0, -3, 4], "radiance": [1000, 1000, 1000]})";
  write_files(dir, {{"scene.json", scene(kCamera, kMeshes + ", " + lights)}, {"m.obj", kGoodObj}});
  const auto d = dir.path().string();
  const std::string scene_file = d + "/scene.json: ";
  const std::vector<std::string> expected = {
      scene_file + "quad_lights[1]: emits away from all geometry (no mesh vertex lies in front of it: it emits along "
                   "cross(edge_u, edge_v), here [0, 1, 0]; swap edge_u and edge_v to turn it around)",
      scene_file + "quad_lights[2]: emits away from all geometry (every mesh vertex lies in its plane: it emits along "
                   "cross(edge_u, edge_v), here [0, -1, 0])",
      scene_file + "sun: below the horizon: its direction [0, -0.6, 0.8] points 36.9 degrees below the plane normal "
                   "to camera.up [0, 1, 0], so the sun shines from underneath the scene (direction points from the "
                   "scene towards the sun; the opposite is [0, 0.6, -0.8])"};

  const auto noisy = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out.png --frames 2");
  ASSERT_EQ(noisy.exit_code, 0) << noisy.output;
  std::vector<std::string> with_prefix;
  for (const auto& w : expected) with_prefix.push_back("icrender: warning: " + w);
  EXPECT_EQ(lines_starting(noisy.output, "icrender: warning: "), with_prefix) << noisy.output;

  const auto quiet = run_cli_in_process("render " + d + "/scene.json -o " + d + "/still.png --quiet --stats " + d + "/stats.json");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output, "");
  EXPECT_EQ(read_json(dir.path() / "stats.json")["warnings"], nlohmann::json(expected));
}

TEST(BadInputNotErrors, GoodLightsGiveNoWarning) {
  TempDir dir;
  write_files(dir, {{"scene.json", scene(kCamera, kMeshes + ", " + kLight + R"(, "sun": {"direction": [0.3, 1, 0.2], "radiance": [1, 1, 1]})")},
                    {"m.obj", kGoodObj}});
  const auto d = dir.path().string();
  const auto result = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out.png --stats " + d + "/stats.json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(lines_starting(result.output, "icrender: warning: "), std::vector<std::string>{}) << result.output;
  EXPECT_EQ(read_json(dir.path() / "stats.json")["warnings"], nlohmann::json::array());
}

// The note on unsupported MTL terms names the materials that use each (up to 3, then a count).
// The glTF that the rows above break renders (its floor glows), and names what it ignores.
TEST(BadInputNotErrors, TheGoodGltfRendersAndNotesWhatItIgnores) {
  TempDir dir;
  write_files(dir, gltf_with([](nlohmann::json& j) {
    j["materials"][0]["extensions"] = nlohmann::json::parse(R"({"KHR_materials_clearcoat": {"clearcoatFactor": 1}})");
  }));
  const auto result = run_cli_in_process(substitute(kGltfArgs + " --width 30 --spp 2 --gi none", dir.path().string()));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("icrender: note: unsupported material terms ignored: m.gltf: KHR_materials_clearcoat ('floor')"),
            std::string::npos) << result.output;
  const icr::Film film = icr::read_image(dir.path() / "out.png");
  EXPECT_EQ(film.height, 20);
  float brightest = 0;
  for (const auto& p : film.pixels) brightest = std::max(brightest, p.x);
  EXPECT_GT(brightest, 0.5f);
}

TEST(BadInputNotErrors, UnsupportedMtlTermsNameTheirMaterials) {
  TempDir dir;
  const std::string mtl =
      "newmtl chrome\nKd 0.5 0.5 0.5\nKs 0.4 0.4 0.4\nmap_Ks a.png\nPs 0.5\nPc 0.3\nmap_Pr r.png\n"
      "newmtl glass\nKd 0.1 0.1 0.1\nKs 0.4 0.4 0.4\nmap_Ks a.png\nnorm a.png\n"
      "newmtl l1\nKd 0.2 0.6 0.2\nmap_bump a.png\nnewmtl l2\nKd 0.2 0.6 0.2\nmap_bump a.png\n"
      "newmtl l3\nKd 0.2 0.6 0.2\nmap_bump a.png\nnewmtl l4\nKd 0.2 0.6 0.2\nmap_bump a.png\n";
  write_files(dir, {{"scene.json", scene()}, {"m.obj", obj_with_material("m.mtl", "chrome")}, {"m.mtl", mtl}});
  const auto d = dir.path().string();
  const auto result = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out.png");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(lines_starting(result.output, "icrender: note: unsupported"),
            std::vector<std::string>{"icrender: note: unsupported material terms ignored: m.obj: Pc (material 'chrome'), "
                                     "Ps (material 'chrome'), map_Ks (materials 'chrome', 'glass'), map_Pr (material 'chrome'), map_bump (materials 'l1', 'l2', 'l3' and 1 more), norm (material 'glass')"})
      << result.output;
}

// An unknown illum is rendered as illum 2, and Kd + Ks above 1 is scaled down: one warning
// line each per OBJ, naming the materials; the render goes on.
TEST(BadInputNotErrors, UnknownIllumAndTooBrightMaterialsAreWarnedAbout) {
  TempDir dir;
  const std::string mtl =
      "newmtl white\nKd 0.8 0.8 0.8\nillum 11\n"
      "newmtl hot\nKd 0.7 0.7 0.7\nKs 0.6 0.2 0.2\nNs 20\nillum 2\n"
      "newmtl odd\nKd 0.5 0.5 0.5\nillum 8\n";
  write_files(dir, {{"scene.json", scene()}, {"m.obj", obj_with_material("m.mtl", "white")}, {"m.mtl", mtl}});
  const auto d = dir.path().string();
  const auto result = run_cli_in_process("render " + d + "/scene.json -o " + d + "/out.png");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(lines_starting(result.output, "icrender: warning: "),
            (std::vector<std::string>{
                "icrender: warning: " + d + "/scene.json: m.obj: Kd + Ks above 1, scaled down (material 'hot')",
                "icrender: warning: " + d + "/scene.json: m.obj: unknown illum, treated as 2 (materials 'white' (illum 11), "
                "'odd' (illum 8))"}))
      << result.output;
}

TEST(BadInputNotErrors, HelpAndVersionExitZero) {
  for (const std::string args : {"--help", "render --help", "--version"}) {
    const auto result = run_cli(args);
    EXPECT_EQ(result.exit_code, 0) << args << "\n" << result.output;
    EXPECT_EQ(result.output.find("icrender: error"), std::string::npos) << args << "\n" << result.output;
    EXPECT_FALSE(result.output.empty()) << args;
  }
}

}  // namespace
