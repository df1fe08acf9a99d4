/*
 * scene.cpp: see scene.h.
 */
#include "scene/scene.h"

#include <algorithm>

#include "core/clock.h"
#include "core/error.h"
#include "core/format.h"
#include "core/hash.h"
#include "scene/gltf.h"
#include "scene/pbr.h"
#include "scene/texture_loads.h"

namespace icr {
namespace {

void append_quad_light(Scene& scene, const QuadLightDesc& quad, size_t index) {
  Material light;
  light.name = "quad_light_" + std::to_string(index);
  light.kd = {0, 0, 0};
  light.ke = quad.radiance;
  scene.materials.push_back(light);
  const uint32_t mat = uint32_t(scene.materials.size() - 1);
  const uint32_t base = uint32_t(scene.positions.size());
  const Vec3 corners[4] = {quad.corner, quad.corner + quad.edge_u, quad.corner + quad.edge_u + quad.edge_v,
                           quad.corner + quad.edge_v};
  for (const Vec3& c : corners) {
    scene.positions.push_back(c);
    scene.bounds.extend(c);
  }
  // Counter-clockwise seen from cross(edge_u, edge_v): the emitting side.
  const uint32_t tris[2][3] = {{base, base + 1, base + 2}, {base, base + 2, base + 3}};
  for (const auto& t : tris) {
    for (uint32_t v : t) {
      scene.indices.push_back(v);
      scene.corner_normals.push_back(Vec3(0));
    }
    scene.corner_uv.insert(scene.corner_uv.end(), 6, 0.0f);
    scene.tri_has_uv.push_back(0);
    scene.tri_material.push_back(mat);
  }
}

// Whether every point of `points` lies behind or in the plane through `corner` with normal `n`
// (unit), within `tolerance`; `some_behind` says whether one lies strictly behind it.
bool none_in_front(const std::vector<Vec3>& points, size_t count, Vec3 corner, Vec3 n, float tolerance,
                   bool& some_behind) {
  some_behind = false;
  for (size_t i = 0; i < count; ++i) {
    const float d = dot(points[i] - corner, n);
    if (d > tolerance) return false;
    if (d < -tolerance) some_behind = true;
  }
  return true;
}

// Lights that cannot reach the scene, one line each: a sun below the horizon (its direction
// below the plane normal to the camera's up) and a quad light with no mesh vertex on its
// emitting side. Cheap tests on the description and the vertices, not on visibility.
std::vector<std::string> light_warnings(const SceneDesc& desc, const Scene& scene, size_t mesh_vertices) {
  std::vector<std::string> warnings;
  const float extent = length(scene.bounds.hi - scene.bounds.lo);
  const float tolerance = 1e-6f * (std::isfinite(extent) ? std::max(extent, 1.0f) : 1.0f);
  for (size_t i = 0; i < desc.quad_lights.size(); ++i) {
    const QuadLightDesc& q = desc.quad_lights[i];
    Vec3 n = cross(q.edge_u, q.edge_v);
    n = n / std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});  // so that squaring cannot overflow
    n = normalize(n);
    bool some_behind = false;
    if (!none_in_front(scene.positions, mesh_vertices, q.corner, n, tolerance, some_behind)) continue;
    const std::string along = "it emits along cross(edge_u, edge_v), here " + vec3_text(n, 3);
    warnings.push_back("quad_lights[" + std::to_string(i) + "]: emits away from all geometry (" +
                       (some_behind ? "no mesh vertex lies in front of it: " + along + "; swap edge_u and edge_v to turn it around"
                                    : "every mesh vertex lies in its plane: " + along) +
                       ")");
  }
  const SunDesc& sun = desc.sun.enabled ? desc.sun : scene.sun;
  if (desc.sun.enabled && scene.sun.enabled)
    warnings.push_back("sun: the scene file's sun is used; the directional light of its glTF mesh is not");
  if (sun.enabled) {
    const Vec3 up = normalize(desc.camera.up / max_component(vmax(desc.camera.up, -desc.camera.up)));
    const float sine = dot(sun.direction, up);
    if (sine < -1e-6f) {
      const float degrees = std::asin(std::min(1.0f, -sine)) * 180.0f / kPi;
      warnings.push_back("sun: below the horizon: its direction " + vec3_text(sun.direction, 3) + " points " +
                         number_text(degrees, 3) + " degrees below the plane normal to camera.up " +
                         vec3_text(desc.camera.up) +
                         ", so the sun shines from underneath the scene (direction points from the scene towards "
                         "the sun; the opposite is " + vec3_text(-sun.direction, 3) + ")");
    }
  }
  return warnings;
}

}  // namespace

bool Scene::uv(size_t tri, const TextureMap& map, float b1, float b2, float& u, float& v) const {
  if (!((tri_has_uv[tri] >> map.set) & 1)) return false;
  const float* uv = map.set == 0 ? &corner_uv[6 * tri] : &corner_uv1[6 * tri];
  const float b0 = 1 - b1 - b2;
  u = b0 * uv[0] + b1 * uv[2] + b2 * uv[4];
  v = b0 * uv[1] + b1 * uv[3] + b2 * uv[5];
  return true;
}

Vec3 Scene::albedo(size_t tri, float b1, float b2, Texture::Detail detail) const {
  const Material& m = materials[tri_material[tri]];
  if (m.mr_texture >= 0) return terms(tri, b1, b2, detail).albedo;
  float u, v;
  if (m.kd_texture < 0 || !uv(tri, m.kd_map, b1, b2, u, v)) return m.kd;
  return vmin(textures[size_t(m.kd_texture)].lookup(m.kd_map, u, v, detail) * m.kd_texture_scale, m.kd_texture_limit);
}

SurfaceTerms Scene::terms(size_t tri, float b1, float b2, Texture::Detail detail) const {
  const Material& m = materials[tri_material[tri]];
  if (m.mr_texture < 0) return {albedo(tri, b1, b2, detail), m.ks, m.phong_exponent};
  // Per texel: the base colour (map_Kd times the factor, else the factor) and metal and
  // roughness (the texel's B and G times the factors; the factors alone without coordinates).
  float u, v;
  Vec3 base = m.base_factor;
  if (m.kd_texture >= 0 && uv(tri, m.kd_map, b1, b2, u, v))
    base = textures[size_t(m.kd_texture)].lookup(m.kd_map, u, v, detail) * m.kd_texture_scale;
  Vec3 texel(1);
  if (uv(tri, m.mr_map, b1, b2, u, v)) texel = textures[size_t(m.mr_texture)].lookup(m.mr_map, u, v, detail);
  return texel_metallic_roughness(m, base, m.metallic_factor * texel.z, m.roughness_factor * texel.y);
}

float Scene::alpha(size_t tri, float b1, float b2) const {
  const Material& m = material(tri);
  float u, v;
  if (m.alpha_texture < 0 || !uv(tri, m.alpha_map, b1, b2, u, v)) return m.alpha;
  const float coverage = m.alpha * textures[size_t(m.alpha_texture)].lookup(m.alpha_map, u, v).x;
  if (m.alpha_cutoff < 0) return coverage;
  return coverage >= m.alpha_cutoff ? 1.0f : 0.0f;
}

bool Scene::has_cutouts() const {
  return std::any_of(materials.begin(), materials.end(), [](const Material& m) { return m.cutout(); });
}

Vec3 Scene::geometric_normal(size_t tri) const {
  const Vec3 a = vertex(tri, 0), b = vertex(tri, 1), c = vertex(tri, 2);
  return normalize(cross(b - a, c - a));
}

Vec3 Scene::shading_normal(size_t tri, float b1, float b2) const {
  const Vec3* n = &corner_normals[3 * tri];
  if (n[0].x == 0 && n[0].y == 0 && n[0].z == 0) return geometric_normal(tri);
  const Vec3 s = n[0] * (1 - b1 - b2) + n[1] * b1 + n[2] * b2;
  const float len = length(s);
  return len > 1e-6f ? s / len : geometric_normal(tri);
}

Scene load_scene(const SceneDesc& desc, TextureLoads& textures) {
  Scene scene;
  const auto start = Clock::now();
  for (const auto& mesh : desc.meshes) {
    if (is_gltf_file(mesh.path)) append_gltf(scene, mesh, textures.missing, textures);
    else append_obj(scene, mesh, textures.missing, textures);
  }
  scene.report.times.meshes_s = seconds_since(start);
  const size_t mesh_vertices = scene.positions.size();
  for (size_t i = 0; i < desc.quad_lights.size(); ++i) append_quad_light(scene, desc.quad_lights[i], i);
  if (scene.triangle_count() == 0) fail(desc.file.string() + ": the scene has no triangles (every mesh is empty)");
  const std::vector<std::string> lights = light_warnings(desc, scene, mesh_vertices);
  scene.report.warnings.insert(scene.report.warnings.end(), lights.begin(), lights.end());
  return scene;
}

Scene load_scene(const SceneDesc& desc) {
  TextureLoads textures;
  Scene scene = load_scene(desc, textures);
  textures.finish(scene);
  return scene;
}

uint64_t scene_fingerprint(const Scene& scene) {
  uint64_t h = fnv1a(scene.positions.data(), scene.positions.size() * sizeof(Vec3));
  h = fnv1a(scene.indices.data(), scene.indices.size() * sizeof(uint32_t), h);
  if (!scene.corner_uv1.empty()) h = fnv1a(scene.corner_uv1.data(), scene.corner_uv1.size() * sizeof(float), h);
  for (const Material& m : scene.materials) {
    h = fnv1a(&m.kd, sizeof(Vec3), h);
    h = fnv1a(&m.ke, sizeof(Vec3), h);
    const float terms[] = {float(m.kind), m.ks.x, m.ks.y, m.ks.z, m.phong_exponent, m.ior,
                           m.tf.x, m.tf.y, m.tf.z, m.alpha, float(m.alpha_texture)};
    h = fnv1a(terms, sizeof terms, h);
    // Only where they differ from the defaults, so that OBJ scenes keep their fingerprints.
    const Vec3 scale = m.kd_texture_scale;
    if (scale.x != 1 || scale.y != 1 || scale.z != 1 || m.alpha_cutoff >= 0) {
      const float more[] = {scale.x, scale.y, scale.z, m.alpha_cutoff};
      h = fnv1a(more, sizeof more, h);
    }
    for (const TextureMap* map : {&m.kd_map, &m.alpha_map, &m.mr_map})
      if (!map->plain() || map->set != 0) {
        const float terms_of_map[] = {float(map->set), float(map->wrap_u), float(map->wrap_v), map->m00, map->m01,
                                      map->m10, map->m11, map->offset_u, map->offset_v};
        h = fnv1a(terms_of_map, sizeof terms_of_map, h);
      }
    if (m.mr_texture >= 0) {
      const float pbr[] = {float(m.mr_texture), m.metallic_factor, m.roughness_factor, m.base_factor.x, m.base_factor.y,
                           m.base_factor.z, m.dielectric_f0.x, m.dielectric_f0.y, m.dielectric_f0.z};
      h = fnv1a(pbr, sizeof pbr, h);
    }
  }
  for (const PointLight& l : scene.point_lights) {
    const float terms[] = {l.position.x, l.position.y, l.position.z, l.intensity.x, l.intensity.y, l.intensity.z,
                           l.axis.x, l.axis.y, l.axis.z, l.cos_inner, l.cos_outer};
    h = fnv1a(terms, sizeof terms, h);
  }
  return h;
}

}  // namespace icr
