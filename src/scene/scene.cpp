/*
 * scene.cpp: see scene.h.
 */
#include "scene/scene.h"

#include "core/error.h"
#include "core/hash.h"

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

}  // namespace

Vec3 Scene::albedo(size_t tri, float b1, float b2, Texture::Detail detail) const {
  const Material& m = materials[tri_material[tri]];
  if (m.kd_texture < 0 || !tri_has_uv[tri]) return m.kd;
  const float* uv = &corner_uv[6 * tri];
  const float b0 = 1 - b1 - b2;
  const float u = b0 * uv[0] + b1 * uv[2] + b2 * uv[4];
  const float v = b0 * uv[1] + b1 * uv[3] + b2 * uv[5];
  return vmin(textures[size_t(m.kd_texture)].bilinear(u, v, detail), Vec3(0.999f));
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

Scene load_scene(const SceneDesc& desc) {
  Scene scene;
  std::vector<MissingTexture> missing;  // of every mesh, named in one message
  for (const auto& mesh : desc.meshes) append_obj(scene, mesh, missing);
  if (!missing.empty()) fail_missing_textures(missing);
  for (size_t i = 0; i < desc.quad_lights.size(); ++i) append_quad_light(scene, desc.quad_lights[i], i);
  if (scene.triangle_count() == 0) fail(desc.file.string() + ": the scene has no triangles (every mesh is empty)");
  return scene;
}

uint64_t scene_fingerprint(const Scene& scene) {
  uint64_t h = fnv1a(scene.positions.data(), scene.positions.size() * sizeof(Vec3));
  h = fnv1a(scene.indices.data(), scene.indices.size() * sizeof(uint32_t), h);
  for (const Material& m : scene.materials) {
    h = fnv1a(&m.kd, sizeof(Vec3), h);
    h = fnv1a(&m.ke, sizeof(Vec3), h);
  }
  return h;
}

}  // namespace icr
