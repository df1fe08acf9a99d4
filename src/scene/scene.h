/*
 * scene.h: the loaded scene in structure-of-arrays form, ready for Embree and shading.
 * All meshes of a scene file are merged into one triangle soup with per-triangle materials;
 * per-corner normals and texture coordinates are kept where the OBJ has them.
 */
#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/math.h"
#include "scene/bsdf.h"
#include "scene/scene_desc.h"
#include "scene/texture.h"

namespace icr {

// A material of the MTL (see scenes/README.md, "Materials"): a diffuse part Kd on every kind,
// plus a Phong lobe (kind diffuse with Ks > 0), a mirror or a smooth dielectric (bsdf.h).
struct Material {
  std::string name;
  Vec3 kd{0.5f, 0.5f, 0.5f};   // Lambertian albedo (linear)
  int kd_texture = -1;          // index into Scene::textures, or -1
  Vec3 ke{0, 0, 0};             // emitted radiance (front side only)
  SurfaceKind kind = SurfaceKind::diffuse;
  Vec3 ks{0, 0, 0};             // Phong lobe, mirror reflectance, or the dielectric's Fresnel scale
  float phong_exponent = 0;     // Ns
  float ior = 1.5f;             // Ni (dielectric)
  Vec3 tf{1, 1, 1};             // the dielectric's transmission scale
  float alpha = 1;              // d as the probability that a ray stops here (cut-outs)
  int alpha_texture = -1;       // map_d: index into Scene::textures (its value in .x), or -1
  Vec3 kd_texture_limit{0.999f, 0.999f, 0.999f};  // map_Kd is clamped to it: Kd + Ks stays below 1
  Vec3 kd_texture_scale{1, 1, 1};  // map_Kd's colour is multiplied by it (glTF's baseColorFactor)
  float alpha_cutoff = -1;       // >= 0: coverage at or above it is opaque, below it clear (glTF MASK)
  TextureMap kd_map, alpha_map;  // how map_Kd and map_d read their textures (glTF: set, transform, wrap)
  // glTF's metallicRoughnessTexture: metal (B) and roughness (G) per texel, times the factors,
  // mapped per texel as scene/pbr.h says (texel_metallic_roughness); -1: none.
  int mr_texture = -1;
  TextureMap mr_map;
  float metallic_factor = 1, roughness_factor = 1;
  Vec3 base_factor{1, 1, 1};     // with mr_texture: the base colour where there is no map_Kd
  Vec3 dielectric_f0{0.04f, 0.04f, 0.04f};  // with mr_texture: a non-metal's specular colour
  bool emissive() const { return ke.x > 0 || ke.y > 0 || ke.z > 0; }
  bool glossy() const { return kind == SurfaceKind::diffuse && max_component(ks) > 0; }
  bool specular() const { return kind != SurfaceKind::diffuse; }
  bool cutout() const { return alpha < 1 || alpha_texture >= 0; }
  // A mirror or dielectric whose untextured diffuse albedo is under kFaintDiffuseShare of its
  // reflectance or transmission (MTL's Kd 0.01 beside Ks 0.95): its pixels show the delta
  // event's image, the diffuse term is a remainder.
  bool faint_diffuse() const {
    constexpr float kFaintDiffuseShare = 0.05f;
    if (!specular() || kd_texture >= 0 || mr_texture >= 0) return false;
    const float other = std::max(max_component(ks), kind == SurfaceKind::dielectric ? max_component(tf) : 0.0f);
    return max_component(kd) <= kFaintDiffuseShare * other;
  }
  // True where one of its texture maps reads glTF's second coordinate set (TEXCOORD_1).
  bool reads_texcoord_set1() const {
    return (kd_texture >= 0 && kd_map.set == 1) || (alpha_texture >= 0 && alpha_map.set == 1) ||
           (mr_texture >= 0 && mr_map.set == 1);
  }
};

// A point or spot light (glTF's KHR_lights_punctual): a delta light, reached by shadow rays only.
struct PointLight {
  std::string name;
  Vec3 position;
  Vec3 intensity;                 // radiant intensity, W/sr per channel
  Vec3 axis{0, 0, -1};            // unit, the way a spot light shines
  float cos_inner = -2, cos_outer = -2;  // a spot's cone (full inside inner, none outside outer); -2: a point light
};

// What shading reads at a point of a triangle: the diffuse albedo and the Phong lobe or mirror
// reflectance with its exponent (per texel where the material has a metallicRoughnessTexture).
struct SurfaceTerms {
  Vec3 albedo{0, 0, 0};
  Vec3 ks{0, 0, 0};
  float exponent = 0;
};

// Wall seconds of the load's phases: the meshes (OBJ and MTL parsing and their conversion;
// textures decode meanwhile), the wait for textures after them (texture_loads.h), and the
// texture tasks' decoding seconds summed over the tasks, which run in parallel (without their
// wait for the image module).
struct LoadTimes {
  double meshes_s = 0, textures_wait_s = 0, texture_decode_s = 0;
};

struct LoadReport {
  LoadTimes times;
  size_t degenerate_skipped = 0;          // zero-area or degenerate triangles dropped at load
  // MTL terms seen and ignored, one entry per OBJ that has some, naming the materials that use
  // them (up to 3 a term): "m.obj: Ks (materials 'chrome', 'glass'), d (material 'glass')".
  std::vector<std::string> unsupported;
  // Lights that cannot reach the scene, one line each, without the file: "sun: below the
  // horizon: ...", "quad_lights[2]: emits away from all geometry (...)"; and MTL materials
  // adjusted at load (an unknown illum, Kd + Ks above 1), one line per OBJ and kind.
  std::vector<std::string> warnings;
};

// Geometry and materials only: the camera, lights' settings and render settings stay in the
// SceneDesc, which the renderer is given beside the Scene.
struct Scene {
  // Geometry, structure of arrays: vertex positions, then 3 indices per triangle.
  std::vector<Vec3> positions;
  std::vector<uint32_t> indices;
  std::vector<uint32_t> tri_material;
  std::vector<Vec3> corner_normals;   // 3 per triangle, zero vector where the OBJ has none
  std::vector<float> corner_uv;       // 6 per triangle (u0 v0 u1 v1 u2 v2)
  // glTF's TEXCOORD_1, 6 per triangle, up to the last triangle whose material reads it (an
  // empty vector in scenes without one); other triangles' entries are zeros.
  std::vector<float> corner_uv1;
  std::vector<uint8_t> tri_has_uv;    // bit s: the triangle has usable coordinates of set s
  std::vector<Material> materials;
  std::vector<Texture> textures;
  Bounds bounds;
  LoadReport report;
  size_t mesh_material_count = 0;     // materials that came from MTL files (not added lights)
  // Lights that came with the meshes (glTF): point and spot lights, and a directional light as a
  // sun (used where the scene file has no sun of its own).
  std::vector<PointLight> point_lights;
  SunDesc sun;

  size_t triangle_count() const { return tri_material.size(); }
  Vec3 vertex(size_t tri, int corner) const { return positions[indices[3 * tri + size_t(corner)]]; }
  Vec3 albedo(size_t tri, float b1, float b2, Texture::Detail detail = Texture::Detail::full) const;
  SurfaceTerms terms(size_t tri, float b1, float b2, Texture::Detail detail = Texture::Detail::full) const;
  // The texture coordinates of `map`'s set at a point; false where the triangle has none.
  bool uv(size_t tri, const TextureMap& map, float b1, float b2, float& u, float& v) const;
  Vec3 geometric_normal(size_t tri) const;  // unit, counter-clockwise winding
  Vec3 shading_normal(size_t tri, float b1, float b2) const;
  const Material& material(size_t tri) const { return materials[tri_material[tri]]; }
  // Coverage of a cut-out at a point: d times map_d's value there (1 for opaque materials).
  float alpha(size_t tri, float b1, float b2) const;
  bool has_cutouts() const;
};

// Loads every mesh of the description and adds its quad lights as emissive geometry, noting
// in report.warnings the lights that cannot reach the scene. Throws InputError for unreadable
// or malformed input.
Scene load_scene(const SceneDesc& desc);

// A hash of the scene's geometry and materials: cache files record it, since records only
// make sense in the scene they were computed for.
uint64_t scene_fingerprint(const Scene& scene);

// A map_Kd that names no file. Collected, so that one message names them all.
struct MissingTexture {
  std::filesystem::path obj;  // the OBJ whose material names it
  std::string file;           // as the MTL writes it, relative to the OBJ's folder
  std::string material;
};

class TextureLoads;
// Appends one OBJ (with its MTL) to `scene` (mesh.cpp), its textures decoding in `textures`
// (scene.textures holds them once textures.finish() returns). A texture that names no file is
// added to `missing` (its material keeps Kd) instead of stopping the load.
void append_obj(Scene& scene, const MeshDesc& mesh, std::vector<MissingTexture>& missing, TextureLoads& textures);
// Appends one glTF file (gltf.cpp): its default scene's meshes, materials, textures (decoding
// in `textures`, as append_obj's) and lights.
void append_gltf(Scene& scene, const MeshDesc& mesh, std::vector<MissingTexture>& missing, TextureLoads& textures);
// Same, throwing InputError that names every missing texture of the OBJ.
void append_obj(Scene& scene, const MeshDesc& mesh);
// Throws InputError naming the missing textures, grouped by OBJ: "OBJ: 2 textures not found
// in DIR: a.png (material 'white'), b.png (materials 'red', 'blue')"; the first ten, then a count.
[[noreturn]] void fail_missing_textures(const std::vector<MissingTexture>& missing);

}  // namespace icr
