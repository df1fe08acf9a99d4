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

#include "core/defaults.h"
#include "core/math.h"
#include "scene/camera.h"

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

enum class GiMode { none, ic, path };

// What sets a record's radius R: Ward's harmonic-mean distance (the paper's) or the Hessian
// bound (gi/hessian.h).
enum class ErrorMetric { ward, hessian };

// How a camera sample's hit looks up the cache (tasks/cached_indirect.h):
//   walk    every sample walks the octree (the paper's one cache read per sample);
//   sample  every sample interpolates, from its tile's gathered candidate set (the same hits,
//           misses and, to float summation order, values as the walk);
//   pixel   a pixel's later samples on the same surface take its last interpolated value where
//           that lookup's anchor record is valid at their own point too (tasks/pixel_irradiance.h):
//           the same hits and misses, so the same records; values within a pixel's variation.
enum class LookupMode { walk, sample, pixel };

// Render settings: defaults here, overridden by the scene file's "render" block, then the CLI.
struct RenderSettings {
  int spp = 64;                   // camera samples per pixel (at most, with adaptive sampling)
  int light_samples = 1;          // area-light samples per camera sample
  GiMode gi = GiMode::ic;
  int bounces = 1;
  int rays_per_record = 512;
  // The record's radius R and the accuracy a that scales it (influence radius a R). The Hessian
  // radius is the default: at a = 0.4 its error is at most Ward's at a = 0.25, with 0.74-1.01x
  // the records (perf/results/error_metric.md). Unset accuracy: the metric's default.
  ErrorMetric error_metric = ErrorMetric::hessian;
  std::optional<float> accuracy;
  float min_spacing_px = 1.5f;    // influence radius clamp, in image pixels
  float max_spacing_px = 20.0f;
  bool overture = true;
  bool gradients = true;          // false: interpolate without gradients (for comparisons)
  int path_spp = 64;              // samples per pixel for --gi path
  // Adaptive sampling: 0 gives every pixel samples_per_pixel(); T > 0 stops a pixel once the
  // standard error of its mean luminance is at most T times that mean (film/pixel_estimate.h),
  // samples_per_pixel() being the most it takes. On by default: flat pixels stop at 8 samples,
  // edges and bright features take up to 64 (perf/results/quality.md).
  float noise_threshold = 0.1f;
  LookupMode lookups = LookupMode::pixel;
  uint32_t seed = 0;              // varies every random stream (independent renders of one scene)

  float accuracy_in_use() const {
    return accuracy ? *accuracy : error_metric == ErrorMetric::hessian ? kDefaultHessianAccuracy : kDefaultAccuracy;
  }
  // Camera samples per pixel of the mode in use: the path tracer has its own count.
  int samples_per_pixel() const { return gi == GiMode::path ? path_spp : spp; }
  int& samples_per_pixel() { return gi == GiMode::path ? path_spp : spp; }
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
};

class AssetPaths;
// Reads and validates a scene file; throws InputError with "file: field: problem".
SceneDesc load_scene_desc(const std::filesystem::path& file, const AssetPaths& assets);
// Same, from text already in memory (for tests and fuzzing); `name` stands in for the file name.
SceneDesc parse_scene_desc(const std::string& text, const std::filesystem::path& name,
                           const AssetPaths& assets);

// Shared validation of camera values, used by the parser and by CLI overrides.
void validate_camera(const CameraDesc& camera, const std::string& where);
void validate_render_settings(const RenderSettings& render, const std::string& where);

// "ward" or "hessian"; throws InputError naming `where` otherwise.
ErrorMetric parse_error_metric(const std::string& name, const std::string& where);
const char* error_metric_name(ErrorMetric metric);
LookupMode parse_lookup_mode(const std::string& name, const std::string& where);

}  // namespace icr
