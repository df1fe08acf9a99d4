/*
 * scene_desc.h: the scene file (JSON, documented in scenes/README.md) parsed once into plain
 * structs. Everything is validated here; downstream code trusts these values.
 *
 * Top-level fields: camera, meshes, quad_lights, sun, sky, render.
 */
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "scene/camera.h"
#include "scene/render_settings.h"

namespace icr {

// Scale, then rotate (degrees about x, then y, then z), then translate.
struct Transform {
  Vec3 scale{1, 1, 1};
  Vec3 rotate_deg{0, 0, 0};
  Vec3 translate{0, 0, 0};
  Vec3 apply_point(Vec3 p) const;
  Vec3 apply_normal(Vec3 n) const;  // for unit normals; inverse-transpose of the linear part
};

struct MeshDesc {
  std::filesystem::path path;          // resolved, existing OBJ file
  Transform transform;
  std::optional<Vec3> default_kd;      // albedo for faces without a material (OBJ without MTL)
};

// One-sided parallelogram emitter: corner + s*edge_u + t*edge_v, emitting along cross(edge_u, edge_v).
struct QuadLightDesc {
  Vec3 corner, edge_u, edge_v, radiance;
};

struct SunDesc {
  bool enabled = false;
  Vec3 direction{0, 1, 0};        // unit, from the surface towards the sun
  float angular_radius_deg = 0.27f;
  Vec3 radiance{0, 0, 0};
};

// One key of a camera path: where the camera is and what it looks at.
struct CameraKey {
  Vec3 eye, look_at, up{0, 1, 0};
  CameraDesc apply(CameraDesc c) const {
    c.eye = eye;
    c.look_at = look_at;
    c.up = up;
    return c;
  }
};

struct SceneDesc {
  std::filesystem::path file;
  CameraDesc camera;
  std::vector<CameraKey> camera_path;  // keyframes for animations, optional
  std::vector<MeshDesc> meshes;
  std::vector<QuadLightDesc> quad_lights;
  SunDesc sun;
  Vec3 sky{0, 0, 0};
  RenderSettings render;
  // Width over height that --width or --height alone keeps (a glTF camera's aspectRatio); 0: none.
  float aspect = 0;
};

class AssetPaths;
// Reads and validates a scene file; throws InputError with "file: field: problem".
SceneDesc load_scene_desc(const std::filesystem::path& file, const AssetPaths& assets);
// Same, from text already in memory (for tests and fuzzing); `name` stands in for the file name.
SceneDesc parse_scene_desc(const std::string& text, const std::filesystem::path& name,
                           const AssetPaths& assets);

// Shared validation of camera values and render settings (their table's rules), used by the
// parser and by CLI overrides; `where` prefixes the field ("render.spp: must be in [1, 65536]").
void validate_camera(const CameraDesc& camera, const std::string& where);
void validate_render_settings(const RenderSettings& render, const std::string& where);

}  // namespace icr
