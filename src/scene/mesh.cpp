/*
 * mesh.cpp: OBJ + MTL through tinyobjloader into the scene's structure of arrays.
 * Faces are triangulated; faces with indices out of range or fewer than 3 vertices, non-finite
 * coordinates, a missing material library or texture, and a mesh without faces are errors
 * (naming the file and, where known, the line); zero-area triangles are skipped and counted.
 * Materials: Kd, Ke, map_Kd, and by illum a Phong lobe, mirror or dielectric (Ks, Ns, Ni, Tf),
 * cut-outs (d, map_d); PBR terms (Pm, Pr) map as glTF's metallic-roughness (scene/pbr.h); see
 * scenes/README.md, "Materials".
 */
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include <tiny_obj_loader.h>

#include "core/error.h"
#include "scene/pbr.h"
#include "scene/scene.h"
#include "scene/texture_loads.h"

namespace icr {
namespace {

// Turns tinyobjloader's warnings into errors where they mean broken input.
void check_obj_warnings(const std::string& warnings, const std::string& obj) {
  std::stringstream lines(warnings);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find("Material file") != std::string::npos && line.find("not found") != std::string::npos)
      fail(obj + ": material library not found (" + line + ")");
    if (line.find("out of bounds") != std::string::npos) fail(obj + ": " + line);
    if (line.find("not found in .mtl") != std::string::npos) fail(obj + ": " + line);
  }
}

// The materials that use each unsupported term, by term.
using UnsupportedTerms = std::map<std::string, std::vector<std::string>>;

void note_unsupported(const tinyobj::material_t& m, UnsupportedTerms& terms) {
  auto note = [&](const char* term) { terms[term].push_back(m.name); };
  if (!m.specular_texname.empty()) note("map_Ks");
  if (!m.bump_texname.empty()) note("map_bump");
  if (!m.normal_texname.empty()) note("norm");
  if (!m.emissive_texname.empty()) note("map_Ke");
  if (!m.ambient_texname.empty()) note("map_Ka");
  if (!m.specular_highlight_texname.empty()) note("map_Ns");
  if (!m.displacement_texname.empty()) note("disp");
  if (!m.reflection_texname.empty()) note("refl");
  if (!m.roughness_texname.empty()) note("map_Pr");
  if (!m.metallic_texname.empty()) note("map_Pm");
  if (!m.sheen_texname.empty()) note("map_Ps");
  if (m.sheen > 0) note("Ps");
  if (m.clearcoat_thickness > 0) note("Pc");
  if (m.clearcoat_roughness > 0) note("Pcr");
  if (m.anisotropy > 0) note("aniso");
  if (m.anisotropy_rotation > 0) note("anisor");
}

// "m.obj: Ks (materials 'chrome', 'glass'), d (materials 'a', 'b', 'c' and 2 more)"; empty
// when the OBJ uses no unsupported term.
std::string describe_unsupported(const UnsupportedTerms& terms, const std::string& obj_name) {
  constexpr size_t kNamed = 3;
  std::string text;
  for (const auto& [term, materials] : terms) {
    std::string names;
    for (size_t i = 0; i < std::min(materials.size(), kNamed); ++i) names += (i ? ", '" : "'") + materials[i] + "'";
    if (materials.size() > kNamed) names += " and " + std::to_string(materials.size() - kNamed) + " more";
    text += (text.empty() ? obj_name + ": " : ", ") + term + " (material" + (materials.size() > 1 ? "s " : " ") + names + ")";
  }
  return text;
}

// Textures of one OBJ: each file read once (per kind of values), decoded by `loads`.
struct TextureCache {
  TextureLoads& loads;
  std::map<std::string, int> index;
};

int load_texture_once(Scene& scene, TextureCache& cache, const std::filesystem::path& file,
                      const std::string& referrer, Texture::Values values = Texture::Values::color) {
  const auto key = file.string() + (values == Texture::Values::coverage ? "\n(coverage)" : "");
  if (auto it = cache.index.find(key); it != cache.index.end()) return it->second;
  return cache.index[key] = cache.loads.add(scene, file, referrer, values);
}

bool finite3(const float* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// Whitespace-separated tokens of one line, without a trailing comment: views into the text,
// so a line costs no allocation.
void tokens_of(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  line = line.substr(0, line.find('#'));
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  for (size_t i = 0; i < line.size();) {
    while (i < line.size() && blank(line[i])) ++i;
    size_t j = i;
    while (j < line.size() && !blank(line[j])) ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
}

// Calls `each(line_number, tokens)` for every line of `text`.
template <class F>
void for_each_line(const std::string& text, F&& each) {
  std::vector<std::string_view> tokens;
  size_t number = 0;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    tokens_of(std::string_view(text).substr(begin, end - begin), tokens);
    each(++number, tokens);
    begin = end + 1;
  }
}

// The whole token as a number, or nullopt. Accepts "nan" and "inf" (so they can be named), a
// leading '+', and reads overflow as inf (reported as not finite), as strtod does.
std::optional<double> parse_number(std::string_view token) {
  const std::string_view digits = !token.empty() && token[0] == '+' ? token.substr(1) : token;
  if (digits.empty() || digits[0] == '+' || (digits[0] == '-' && token.size() != digits.size())) return std::nullopt;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc()) return ptr == digits.data() + digits.size() ? std::optional<double>(v) : std::nullopt;
  if (ec != std::errc::result_out_of_range) return std::nullopt;
  const std::string copy(token);  // out of range: strtod says whether it overflows or underflows
  char* end = nullptr;
  v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  return v;
}

std::optional<long long> parse_index(std::string_view token) {
  const std::string_view head = token.substr(0, token.find('/'));
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(head.data(), head.data() + head.size(), v);
  if (ec != std::errc() || ptr != head.data() + head.size()) return std::nullopt;
  return v;
}

// The whole file in one allocation of its size: a growing buffer and its copy would touch three
// times the pages, and a fresh page costs a fault.
std::string read_text(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(file, ec);
  const uintmax_t size = regular ? std::filesystem::file_size(file, ec) : 0;
  std::ifstream in(file, std::ios::binary);
  if (!regular || ec || !in) fail(file.string() + ": cannot read " + what);
  std::string text(size_t(size), '\0');
  in.read(text.data(), std::streamsize(text.size()));
  if (size_t(in.gcount()) != text.size()) fail(file.string() + ": cannot read " + what);
  return text;
}

// The MTL terms that tinyobjloader gives a default of its own when absent (Ni 1, Ks 0, Tf 0,
// where a dielectric's are Ni 1.5, Ks 1, Tf 1), per material name.
struct WrittenTerms {
  bool ni = false, ks = false, tf = false;
  bool ns = false, pr = false, pm = false;  // Pr or Pm: the PBR mapping (scene/pbr.h)
};
using MtlTermsWritten = std::map<std::string, WrittenTerms>;

// The numeric terms the renderer uses must be finite numbers (tinyobjloader reads "nan" as 0
// without a word): Kd and Ke 3 numbers, Ks and Tf 1 or 3, Ns, Ni, d, Tr and illum 1; Ni > 0,
// Ns >= 0. Errors name the file, the line and the material. Notes which terms each material writes.
void precheck_mtl(const std::filesystem::path& file, MtlTermsWritten& written) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail(file.string() + ": material library is a folder");
  if (!std::filesystem::is_regular_file(file, ec)) return;  // tinyobjloader reports it missing
  std::string material;
  for_each_line(read_text(file, "material library"), [&](size_t number, const std::vector<std::string_view>& t) {
    if (t.empty()) return;
    if (t[0] == "newmtl") {
      material = t.size() > 1 ? std::string(t[1]) : "";
      return;
    }
    const bool triple = t[0] == "Kd" || t[0] == "Ke";
    const bool one_or_three = t[0] == "Ks" || t[0] == "Tf";
    const bool single = t[0] == "Ns" || t[0] == "Ni" || t[0] == "d" || t[0] == "Tr" || t[0] == "illum" || t[0] == "Pr" ||
                        t[0] == "Pm";
    if (!triple && !one_or_three && !single) return;
    const std::string where = file.string() + ": line " + std::to_string(number) + ": " + std::string(t[0]);
    const std::string of = " (material '" + material + "')";
    if (triple && t.size() != 4) fail(where + ": expected 3 numbers" + of);
    if (one_or_three && t.size() != 2 && t.size() != 4) fail(where + ": expected 1 or 3 numbers" + of);
    if (single && t.size() != 2) fail(where + ": expected 1 number" + of);
    for (size_t i = 1; i < t.size(); ++i) {
      const auto v = parse_number(t[i]);
      if (!v) fail(where + ": '" + std::string(t[i]) + "' is not a number" + of);
      if (!std::isfinite(*v)) fail(where + ": '" + std::string(t[i]) + "' is not a finite number" + of);
      if (t[0] == "Ni" && !(*v > 0)) fail(where + ": the index of refraction must be > 0, got " + std::string(t[i]) + of);
      if (t[0] == "Ns" && *v < 0) fail(where + ": the Phong exponent must be >= 0, got " + std::string(t[i]) + of);
    }
    WrittenTerms& terms = written[material];
    if (t[0] == "Ni") terms.ni = true;
    if (t[0] == "Ks") terms.ks = true;
    if (t[0] == "Tf") terms.tf = true;
    if (t[0] == "Ns") terms.ns = true;
    if (t[0] == "Pr") terms.pr = true;
    if (t[0] == "Pm") terms.pm = true;
  });
}

// A pass over the OBJ text before tinyobjloader, which reads "nan", "inf" or "abc" as a
// coordinate without complaint and drops faces of fewer than 3 vertices: vertex lines must hold
// finite numbers, faces at least 3 indices in range, and the mesh at least one face. Errors
// name the line.
void precheck_obj(const std::filesystem::path& file, const std::string& obj, MtlTermsWritten& written) {
  size_t vertices = 0, faces = 0;
  long long max_index = 0;
  size_t max_index_line = 0;
  for_each_line(read_text(file, "OBJ file"), [&](size_t number, const std::vector<std::string_view>& t) {
    if (t.empty()) return;
    auto where = [&] { return obj + ": line " + std::to_string(number); };
    if (t[0] == "v") {
      if (t.size() < 4) fail(where() + ": a vertex needs 3 coordinates");
      for (size_t i = 1; i < t.size(); ++i) {
        const auto v = parse_number(t[i]);
        if (!v) fail(where() + ": vertex coordinate '" + std::string(t[i]) + "' is not a number");
        if (!std::isfinite(*v)) fail(where() + ": vertex coordinate '" + std::string(t[i]) + "' is not a finite number");
        if (std::fabs(*v) > 1e30) fail(where() + ": vertex coordinate '" + std::string(t[i]) + "' is out of range");
      }
      ++vertices;
    } else if (t[0] == "f") {
      if (t.size() < 4) fail(where() + ": a face needs at least 3 vertices");
      for (size_t i = 1; i < t.size(); ++i) {
        const auto index = parse_index(t[i]);
        if (!index || *index == 0) fail(where() + ": bad face vertex '" + std::string(t[i]) + "'");
        if (*index < 0 && -*index > (long long)vertices)
          fail(where() + ": face vertex " + std::string(t[i]) + " reaches before the first vertex (" + std::to_string(vertices) +
               " defined so far)");
        if (*index > max_index) max_index = *index, max_index_line = number;
      }
      ++faces;
    } else if (t[0] == "mtllib") {
      for (size_t i = 1; i < t.size(); ++i) precheck_mtl(file.parent_path() / t[i], written);
    }
  });
  if (max_index > (long long)vertices)
    fail(obj + ": line " + std::to_string(max_index_line) + ": face references vertex " + std::to_string(max_index) +
         " but the file has only " + std::to_string(vertices));
  if (faces == 0) fail(obj + ": empty mesh: the file has no faces");
}

// tinyobjloader's reading of the OBJ after our pre-pass; malformed input and the warnings that
// mean broken input are errors.
tinyobj::ObjReader read_obj(const MeshDesc& mesh, const std::string& obj, MtlTermsWritten& written) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = mesh.path.parent_path().string();
  precheck_obj(mesh.path, obj, written);
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(obj, config)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    for (auto& c : err) if (c == '\n') c = ' ';
    fail(obj + ": malformed OBJ: " + (err.empty() ? "cannot be parsed" : err));
  }
  check_obj_warnings(reader.Warning(), obj);
  if (!reader.Error().empty()) {
    std::string err = reader.Error();
    for (auto& c : err) if (c == '\n') c = ' ';
    fail(obj + ": " + err);
  }
  const auto& vertices = reader.GetAttrib().vertices;
  for (size_t v = 0; v < vertices.size() / 3; ++v)
    if (!finite3(&vertices[3 * v])) fail(obj + ": vertex " + std::to_string(v + 1) + " has a non-finite coordinate");
  return reader;
}

// Where one OBJ's materials start in Scene::materials, and the fallback for faces without one.
struct MaterialRange {
  uint32_t base = 0;
  size_t count = 0;
  uint32_t fallback = 0;
  uint32_t of(int obj_material) const {
    return obj_material >= 0 && size_t(obj_material) < count ? base + uint32_t(obj_material) : fallback;
  }
};

// One of a material's maps (map_Kd, map_d: `texname`), resolved against the OBJ's folder and
// read once per OBJ; -1 without one, and -1 for one that names no file, which is added to
// `missing`. `what` names it in messages ("OBJ: material 'name'[: map_d]").
int material_texture(Scene& scene, TextureCache& cache, const MeshDesc& mesh, const tinyobj::material_t& m,
                     const std::string& texname, const std::string& what, std::vector<MissingTexture>& missing,
                     Texture::Values values) {
  if (texname.empty()) return -1;
  const auto file = mesh.path.parent_path() / texname;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    missing.push_back({mesh.path, texname, m.name});
    return -1;
  }
  return load_texture_once(scene, cache, file, what, values);
}

int kd_texture(Scene& scene, TextureCache& cache, const MeshDesc& mesh, const tinyobj::material_t& m,
               const std::string& obj, std::vector<MissingTexture>& missing) {
  return material_texture(scene, cache, mesh, m, m.diffuse_texname, obj + ": material '" + m.name + "'", missing,
                          Texture::Values::color);
}

// A material's map_d as a coverage texture.
int alpha_texture(Scene& scene, TextureCache& cache, const MeshDesc& mesh, const tinyobj::material_t& m,
                  const std::string& obj, std::vector<MissingTexture>& missing) {
  return material_texture(scene, cache, mesh, m, m.alpha_texname, obj + ": material '" + m.name + "': map_d", missing,
                          Texture::Values::coverage);
}

// Materials adjusted at load ("'name'", "'name' (illum 11)"), by what was adjusted: warned
// about once per OBJ.
using Adjustments = std::map<std::string, std::vector<std::string>>;

SurfaceKind kind_of_illum(int illum, const std::string& name, Adjustments& adjusted) {
  switch (illum) {
    case 0: case 1: case 2: return SurfaceKind::diffuse;
    case 3: case 5: return SurfaceKind::mirror;
    case 4: case 6: case 7: case 9: return SurfaceKind::dielectric;
    default:
      adjusted["unknown illum, treated as 2"].push_back("'" + name + "' (illum " + std::to_string(illum) + ")");
      return SurfaceKind::diffuse;
  }
}

// Kind, Ks, Ns, Ni, Tf and d (bsdf.h); Kd + Ks (or Kd + Tf) above 1 in a channel is scaled
// down to 0.999, keeping the two terms' ratio; a map_Kd is clamped to 0.999 - Ks instead
// (mat.kd_texture must be set).
void set_scattering(Material& mat, const tinyobj::material_t& m, const WrittenTerms& written, Adjustments& adjusted) {
  mat.kind = kind_of_illum(m.illum, m.name, adjusted);
  const bool dielectric = mat.kind == SurfaceKind::dielectric;
  mat.ks = written.ks || !dielectric ? Vec3(m.specular[0], m.specular[1], m.specular[2]) : Vec3(1);
  mat.tf = written.tf || !dielectric ? Vec3(m.transmittance[0], m.transmittance[1], m.transmittance[2]) : Vec3(1);
  mat.ks = vmax(mat.ks, Vec3(0));
  mat.tf = vmax(mat.tf, Vec3(0));
  mat.phong_exponent = std::max(0.0f, m.shininess);
  mat.ior = written.ni ? m.ior : 1.5f;
  mat.alpha = dielectric ? 1.0f : std::clamp(m.dissolve, 0.0f, 1.0f);
  const Vec3 other_max = dielectric ? vmax(mat.ks, mat.tf) : mat.ks;
  mat.kd_texture_limit = vmax(Vec3(0), Vec3(0.999f) - vmin(other_max, Vec3(0.999f)));
  if (mat.kd_texture >= 0) return;  // the texture replaces Kd and is clamped to kd_texture_limit
  bool scaled = false;
  for (Vec3* other : {&mat.ks, &mat.tf}) {
    if (other == &mat.tf && !dielectric) continue;
    for (int c = 0; c < 3; ++c) {
      const float sum = mat.kd[c] + (*other)[c];
      if (sum <= 1) continue;
      mat.kd[c] *= 0.999f / sum;
      (*other)[c] *= 0.999f / sum;
      scaled = true;
    }
  }
  if (scaled) adjusted[dielectric ? "Kd + Ks or Kd + Tf above 1, scaled down" : "Kd + Ks above 1, scaled down"]
      .push_back("'" + m.name + "'");
}

// Pm and Pr as glTF's metallic and roughness, Kd (or map_Kd) as the base colour; without Pr, the
// roughness of Ns (0.5 without either).
void set_pbr(Material& mat, const tinyobj::material_t& m, const WrittenTerms& written) {
  MetallicRoughness p;
  p.base = vmax(Vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]), Vec3(0));
  if (mat.kd_texture >= 0) p.base = Vec3(1);
  p.metallic = written.pm ? m.metallic : 0.0f;
  p.roughness = written.pr ? m.roughness : written.ns ? exponent_to_roughness(m.shininess) : 0.5f;
  apply_metallic_roughness(mat, p);
}

// "m.obj: unknown illum, treated as 2 (material 'a' (illum 11))": one line per adjustment.
void warn_adjustments(Scene& scene, const Adjustments& adjusted, const std::string& obj_name) {
  constexpr size_t kNamed = 3;
  for (const auto& [what, materials] : adjusted) {
    std::string names;
    for (size_t i = 0; i < std::min(materials.size(), kNamed); ++i) names += (i ? ", " : "") + materials[i];
    if (materials.size() > kNamed) names += " and " + std::to_string(materials.size() - kNamed) + " more";
    scene.report.warnings.push_back(obj_name + ": " + what + " (material" + (materials.size() > 1 ? "s " : " ") + names + ")");
  }
}

// The MTL's materials (Kd, Ke, scattering and textures; unsupported terms noted), then one
// fallback material.
MaterialRange append_materials(Scene& scene, const MeshDesc& mesh, const std::vector<tinyobj::material_t>& materials,
                               const std::string& obj, const MtlTermsWritten& written,
                               std::vector<MissingTexture>& missing, TextureLoads& loads) {
  MaterialRange range;
  range.base = uint32_t(scene.materials.size());
  range.count = materials.size();
  UnsupportedTerms unsupported;
  Adjustments adjusted;
  TextureCache texture_cache{loads, {}};
  for (const auto& m : materials) {
    Material mat;
    mat.name = m.name;
    mat.kd = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
    mat.ke = {m.emission[0], m.emission[1], m.emission[2]};
    if (!is_finite(mat.kd) || !is_finite(mat.ke) || mat.kd.x < 0 || mat.kd.y < 0 || mat.kd.z < 0 ||
        mat.ke.x < 0 || mat.ke.y < 0 || mat.ke.z < 0)
      fail(obj + ": material '" + m.name + "' has a negative or non-finite Kd or Ke");
    mat.kd = vmin(mat.kd, Vec3(0.999f));  // energy conservation for the light transport
    mat.kd_texture = kd_texture(scene, texture_cache, mesh, m, obj, missing);
    const auto terms = written.find(m.name);
    const WrittenTerms mtl_terms = terms == written.end() ? WrittenTerms() : terms->second;
    set_scattering(mat, m, mtl_terms, adjusted);
    if ((mtl_terms.pr || mtl_terms.pm) && mat.kind != SurfaceKind::dielectric) set_pbr(mat, m, mtl_terms);
    if (!std::isfinite(mat.ior) || !(mat.ior > 0))
      fail(obj + ": material '" + m.name + "': Ni must be a finite number > 0");  // precheck_mtl names the line
    mat.alpha_texture = alpha_texture(scene, texture_cache, mesh, m, obj, missing);
    note_unsupported(m, unsupported);
    scene.materials.push_back(mat);
  }
  scene.mesh_material_count += materials.size();
  Material fallback;
  fallback.name = "default";
  fallback.kd = mesh.default_kd.value_or(Vec3(0.5f));
  scene.materials.push_back(fallback);
  range.fallback = uint32_t(scene.materials.size() - 1);
  if (!unsupported.empty()) scene.report.unsupported.push_back(describe_unsupported(unsupported, mesh.path.filename().string()));
  warn_adjustments(scene, adjusted, mesh.path.filename().string());
  return range;
}

// Positions are shared per OBJ vertex, transformed; returns the index of the first.
uint32_t append_positions(Scene& scene, const MeshDesc& mesh, const tinyobj::attrib_t& attrib, const std::string& obj) {
  const uint32_t vertex_base = uint32_t(scene.positions.size());
  for (size_t v = 0; v < attrib.vertices.size() / 3; ++v) {
    const Vec3 p = mesh.transform.apply_point({attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]});
    if (!is_finite(p) || std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) > 1e30f)
      fail(obj + ": vertex " + std::to_string(v + 1) + " is out of range after the mesh transform");
    scene.positions.push_back(p);
  }
  return vertex_base;
}

// One triangle's corners as the OBJ gives them: vertex, normal (transformed; zero where the OBJ
// has none) and texture coordinates.
struct Corners {
  uint32_t vertex[3];
  Vec3 normal[3];
  float uv[6] = {0, 0, 0, 0, 0, 0};
  bool has_uv = true;
};

Corners read_corners(const tinyobj::shape_t& shape, size_t f, const tinyobj::attrib_t& attrib, const MeshDesc& mesh,
                     uint32_t vertex_base, const std::string& obj) {
  const size_t vertex_count = attrib.vertices.size() / 3;
  Corners k;
  for (int c = 0; c < 3; ++c) {
    const tinyobj::index_t& ix = shape.mesh.indices[3 * f + size_t(c)];
    if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= vertex_count)
      fail(obj + ": shape '" + shape.name + "' face " + std::to_string(f + 1) + " references vertex " +
           std::to_string(ix.vertex_index + 1) + " of " + std::to_string(vertex_count));
    k.vertex[c] = vertex_base + uint32_t(ix.vertex_index);
    if (ix.normal_index >= 0 && size_t(ix.normal_index) < attrib.normals.size() / 3 &&
        finite3(&attrib.normals[3 * size_t(ix.normal_index)])) {
      const float* n = &attrib.normals[3 * size_t(ix.normal_index)];
      const Vec3 nn(n[0], n[1], n[2]);
      k.normal[c] = length(nn) > 0 ? mesh.transform.apply_normal(normalize(nn)) : Vec3(0);
    }
    if (ix.texcoord_index >= 0 && size_t(ix.texcoord_index) < attrib.texcoords.size() / 2) {
      k.uv[2 * c] = attrib.texcoords[2 * size_t(ix.texcoord_index)];
      k.uv[2 * c + 1] = attrib.texcoords[2 * size_t(ix.texcoord_index) + 1];
      if (!std::isfinite(k.uv[2 * c]) || !std::isfinite(k.uv[2 * c + 1])) k.has_uv = false;
    } else {
      k.has_uv = false;
    }
  }
  return k;
}

// Degenerate: no area, or so thin that its normal is not representable.
bool degenerate(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = cross(b - a, c - a);
  return !(length(n) > 1e-12f * std::max(1.0f, dot(b - a, b - a) + dot(c - a, c - a))) || !is_finite(normalize(n));
}

// Appends one triangle (skipping and counting it when degenerate).
void append_triangle(Scene& scene, const Corners& k, uint32_t material) {
  const Vec3 a = scene.positions[k.vertex[0]], b = scene.positions[k.vertex[1]], c = scene.positions[k.vertex[2]];
  if (degenerate(a, b, c)) {
    ++scene.report.degenerate_skipped;
    return;
  }
  for (int i = 0; i < 3; ++i) {
    scene.indices.push_back(k.vertex[i]);
    const bool usable = length(k.normal[i]) > 0.5f && is_finite(k.normal[i]);
    scene.corner_normals.push_back(usable ? k.normal[i] : Vec3(0));
  }
  scene.corner_uv.insert(scene.corner_uv.end(), k.uv, k.uv + 6);
  scene.tri_has_uv.push_back(k.has_uv ? 1 : 0);
  scene.tri_material.push_back(material);
  scene.bounds.extend(a);
  scene.bounds.extend(b);
  scene.bounds.extend(c);
}

// Every shape's triangles; a mesh left without a usable triangle is an error.
void append_faces(Scene& scene, const MeshDesc& mesh, const tinyobj::ObjReader& reader, uint32_t vertex_base,
                  const MaterialRange& materials, const std::string& obj) {
  const size_t triangles_before = scene.triangle_count(), skipped_before = scene.report.degenerate_skipped;
  for (const auto& shape : reader.GetShapes()) {
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      if (shape.mesh.num_face_vertices[f] != 3) fail(obj + ": shape '" + shape.name + "' has a face that is not a triangle");
      const Corners corners = read_corners(shape, f, reader.GetAttrib(), mesh, vertex_base, obj);
      append_triangle(scene, corners, materials.of(shape.mesh.material_ids.empty() ? -1 : shape.mesh.material_ids[f]));
    }
  }
  if (scene.triangle_count() == triangles_before)
    fail(obj + ": empty mesh: no usable triangles (" +
         std::to_string(scene.report.degenerate_skipped - skipped_before) + " degenerate ones skipped)");
}

}  // namespace

void append_obj(Scene& scene, const MeshDesc& mesh, std::vector<MissingTexture>& missing, TextureLoads& textures) {
  const std::string obj = mesh.path.string();
  MtlTermsWritten written;
  const tinyobj::ObjReader reader = read_obj(mesh, obj, written);
  const MaterialRange materials = append_materials(scene, mesh, reader.GetMaterials(), obj, written, missing, textures);
  const uint32_t vertex_base = append_positions(scene, mesh, reader.GetAttrib(), obj);
  append_faces(scene, mesh, reader, vertex_base, materials, obj);
}

void append_obj(Scene& scene, const MeshDesc& mesh) {
  std::vector<MissingTexture> missing;
  TextureLoads textures;
  append_obj(scene, mesh, missing, textures);
  textures.finish(scene);
  if (!missing.empty()) fail_missing_textures(missing);
}

void fail_missing_textures(const std::vector<MissingTexture>& missing) {
  constexpr size_t kNamed = 10;
  // Grouped by OBJ, each texture once with the materials that name it, in the order met.
  struct Entry {
    std::string file;
    std::vector<std::string> materials;
  };
  std::vector<std::pair<std::filesystem::path, std::vector<Entry>>> groups;
  for (const auto& m : missing) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == m.obj; });
    if (group == groups.end()) group = groups.insert(groups.end(), {m.obj, {}});
    auto& entries = group->second;
    auto entry = std::find_if(entries.begin(), entries.end(), [&](const Entry& e) { return e.file == m.file; });
    if (entry == entries.end()) entry = entries.insert(entries.end(), {m.file, {}});
    if (std::find(entry->materials.begin(), entry->materials.end(), m.material) == entry->materials.end())
      entry->materials.push_back(m.material);
  }
  std::string message;
  size_t named = 0, total = 0;
  for (const auto& [obj, entries] : groups) {
    total += entries.size();
    if (named == kNamed) continue;
    const auto dir = obj.parent_path().empty() ? std::filesystem::path(".") : obj.parent_path();
    message += (message.empty() ? "" : "; ") + obj.string() + ": " +
               (entries.size() == 1 ? std::string("texture") : std::to_string(entries.size()) + " textures") +
               " not found in " + dir.string() + ": ";
    for (size_t i = 0; i < entries.size() && named < kNamed; ++i, ++named) {
      std::string materials;
      for (const auto& name : entries[i].materials) materials += (materials.empty() ? "'" : ", '") + name + "'";
      message += (i ? ", " : "") + entries[i].file + " (material" + (entries[i].materials.size() > 1 ? "s " : " ") +
                 materials + ")";
    }
  }
  if (total > named) message += ", and " + std::to_string(total - named) + " more";
  fail(message);
}

}  // namespace icr
