/*
 * scene_desc.cpp: see scene_desc.h. The scene schema over the strict reader (json_reader.h):
 * every missing, mistyped or unknown field is named with its path and, where the file holds it,
 * its line and column: "cornell.json: line 3, column 5: camera: unknown field "lookat" (did you
 * mean "look_at"?)". All messages leave through parse_scene_desc, which adds the file and the place.
 */
#include "scene/scene_desc.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/format.h"
#include "scene/assets.h"
#include "scene/json_reader.h"

namespace icr {
namespace {

constexpr int kMaxImageSide = 16384;

void require_nonnegative(Vec3 v, const std::string& where) {
  if (v.x < 0 || v.y < 0 || v.z < 0) fail(where + ": must not be negative");
}

CameraDesc read_camera(const ObjectReader& r) {
  CameraDesc c;
  c.eye = r.vec3("eye");
  c.look_at = r.vec3("look_at");
  c.up = r.vec3("up", Vec3{0, 1, 0});
  c.vfov_deg = r.number("fov");
  c.width = r.integer("width", 600);
  c.height = r.integer("height", 400);
  return c;
}

Transform read_transform(const ObjectReader& r) {
  Transform t;
  if (r.has("scale")) {
    const json& s = r.get("scale");
    t.scale = s.is_number() ? Vec3(ObjectReader::as_number(s, r.path("scale")))
                            : ObjectReader::as_vec3(s, r.path("scale"));
    if (t.scale.x == 0 || t.scale.y == 0 || t.scale.z == 0) fail(r.path("scale") + ": must not be zero");
  }
  t.rotate_deg = r.vec3("rotate_deg", Vec3{0, 0, 0});
  t.translate = r.vec3("translate", Vec3{0, 0, 0});
  return t;
}

MeshDesc read_mesh(const ObjectReader& r, const std::filesystem::path& scene_dir, const AssetPaths& assets) {
  MeshDesc m;
  const std::string file = r.string("file");
  m.path = assets.resolve(file, scene_dir, r.path("file"));
  if (r.has("transform"))
    m.transform = read_transform(ObjectReader(r.get("transform"), r.path("transform"), {"scale", "rotate_deg", "translate"}));
  if (r.has("default_kd")) {
    m.default_kd = r.vec3("default_kd");
    require_nonnegative(*m.default_kd, r.path("default_kd"));
    if (max_component(*m.default_kd) >= 1.0f) fail(r.path("default_kd") + ": albedo must be below 1");
  }
  return m;
}

bool is_zero(Vec3 v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// Why cross(edge_u, edge_v) is zero: an edge of zero length, parallel edges, or edges so short
// that the area underflows.
[[noreturn]] void fail_zero_area(const QuadLightDesc& q, const ObjectReader& r) {
  const bool u_zero = is_zero(q.edge_u), v_zero = is_zero(q.edge_v);
  if (u_zero && v_zero) fail_at(r.path("edge_u"), r.place() + ": edge_u and edge_v are both zero, so the quad has no area");
  if (u_zero) fail(r.path("edge_u") + ": is the zero vector, so the quad has no area");
  if (v_zero) fail(r.path("edge_v") + ": is the zero vector, so the quad has no area");
  // Each edge scaled to a largest component of 1: the angle between them decides.
  const Vec3 u = q.edge_u / max_component(vmax(q.edge_u, -q.edge_u));
  const Vec3 v = q.edge_v / max_component(vmax(q.edge_v, -q.edge_v));
  if (length(cross(u, v)) <= 1e-6f * length(u) * length(v))
    fail_at(r.path("edge_u"), r.place() + ": edge_u and edge_v are parallel, so the quad has no area");
  fail_at(r.path("edge_u"), r.place() + ": edge_u and edge_v are too short: the quad's area is zero in single precision");
}

QuadLightDesc read_quad(const ObjectReader& r) {
  QuadLightDesc q;
  q.corner = r.vec3("corner");
  q.edge_u = r.vec3("edge_u");
  q.edge_v = r.vec3("edge_v");
  q.radiance = r.vec3("radiance");
  require_nonnegative(q.radiance, r.path("radiance"));
  const float area = length(cross(q.edge_u, q.edge_v));
  if (!(area > 0)) fail_zero_area(q, r);
  if (!std::isfinite(area) || !is_finite(q.corner + q.edge_u + q.edge_v))
    fail(r.path("edge_u") + ": the quad is too large");
  return q;
}

SunDesc read_sun(const ObjectReader& r) {
  SunDesc s;
  s.enabled = true;
  Vec3 dir = r.vec3("direction");
  const float largest = std::max(std::fabs(dir.x), std::max(std::fabs(dir.y), std::fabs(dir.z)));
  if (!(largest > 0)) fail(r.path("direction") + ": must not be the zero vector");
  dir = dir / largest;  // so that squaring cannot overflow
  s.direction = normalize(dir);
  s.angular_radius_deg = r.number("angular_radius_deg", 0.27f);
  if (!(s.angular_radius_deg > 0 && s.angular_radius_deg < 45))
    fail(r.path("angular_radius_deg") + ": must be in (0, 45) degrees");
  s.radiance = r.vec3("radiance");
  require_nonnegative(s.radiance, r.path("radiance"));
  return s;
}

// The index of `name` among a choice setting's names; an unknown name is refused naming `where`.
int choice_index(const SettingSpec& spec, const std::string& name, const std::string& where) {
  for (size_t i = 0; i < spec.choices.size(); ++i)
    if (name == spec.choices[i]) return int(i);
  std::string expected;
  for (size_t i = 0; i < spec.choices.size(); ++i)
    expected += (i == 0 ? "" : i + 1 == spec.choices.size() ? " or " : ", ") + std::string(spec.choices[i]);
  fail(where + ": unknown " + spec.noun + " '" + name + "' (expected " + expected + ")");
}

// The "render" block's fields: the settings of render_setting_table() that scene files hold.
std::vector<std::string> render_fields() {
  std::vector<std::string> fields;
  for (const SettingSpec& spec : render_setting_table())
    if (spec.in_scene) fields.push_back(spec.key);
  return fields;
}

RenderSettings read_render(const ObjectReader& r) {
  RenderSettings s;
  for (const SettingSpec& spec : render_setting_table()) {
    if (!spec.in_scene || !r.has(spec.key)) continue;
    switch (spec.kind) {
      case SettingKind::integer:
      case SettingKind::unsigned_integer: spec.set(s, r.integer(spec.key, 0)); break;
      case SettingKind::real: spec.set(s, r.number(spec.key)); break;
      case SettingKind::boolean: spec.set(s, r.boolean(spec.key, false)); break;
      case SettingKind::choice: spec.set(s, choice_index(spec, r.string(spec.key), r.path(spec.key))); break;
    }
  }
  return s;
}

}  // namespace

Vec3 Transform::apply_point(Vec3 p) const {
  p = p * scale;
  const float rx = rotate_deg.x * kPi / 180, ry = rotate_deg.y * kPi / 180, rz = rotate_deg.z * kPi / 180;
  p = {p.x, p.y * std::cos(rx) - p.z * std::sin(rx), p.y * std::sin(rx) + p.z * std::cos(rx)};
  p = {p.x * std::cos(ry) + p.z * std::sin(ry), p.y, -p.x * std::sin(ry) + p.z * std::cos(ry)};
  p = {p.x * std::cos(rz) - p.y * std::sin(rz), p.x * std::sin(rz) + p.y * std::cos(rz), p.z};
  return p + translate;
}

Vec3 Transform::apply_normal(Vec3 n) const {
  Transform linear = *this;
  linear.translate = {0, 0, 0};
  linear.scale = {1 / scale.x, 1 / scale.y, 1 / scale.z};
  return normalize(linear.apply_point(n));
}

void validate_camera(const CameraDesc& c, const std::string& where) {
  if (!(c.vfov_deg > 0 && c.vfov_deg < 180))
    fail(where + ".fov: field of view must be in (0, 180) degrees, got " + number_text(c.vfov_deg));
  // Checked before anything is allocated for the image.
  if (c.width < 1 || c.width > kMaxImageSide)
    fail(where + ".width: must be in [1, " + std::to_string(kMaxImageSide) + "] pixels, got " + std::to_string(c.width));
  if (c.height < 1 || c.height > kMaxImageSide)
    fail(where + ".height: must be in [1, " + std::to_string(kMaxImageSide) + "] pixels, got " + std::to_string(c.height));
  const Vec3 forward = c.look_at - c.eye;
  if (!is_finite(forward) || !std::isfinite(length(forward))) fail(where + ".look_at: too far from eye");
  if (length(forward) <= 0) fail(where + ".look_at: eye and look_at coincide");
  if (!std::isfinite(length(c.up))) fail(where + ".up: too long");
  if (length(cross(forward, c.up)) <= 1e-6f * length(forward) * length(c.up))
    fail(where + ".up: parallel to the view direction (or zero)");
}

void validate_render_settings(const RenderSettings& s, const std::string& where) {
  for (const SettingSpec& spec : render_setting_table())
    if (spec.valid && !spec.valid(s)) fail(where + "." + spec.key + ": " + spec.rule);
}

namespace {

SceneDesc parse_checked(const std::string& text, const std::filesystem::path& name, const AssetPaths& assets) {
  const json root = parse_strict_json(text);
  SceneDesc scene;
  scene.file = name;
  const auto scene_dir = name.parent_path().empty() ? std::filesystem::path(".") : name.parent_path();
  ObjectReader r(root, "", {"camera", "meshes", "quad_lights", "camera_path", "sun", "sky", "render"});
  scene.camera = read_camera(ObjectReader(r.get("camera"), r.path("camera"), {"eye", "look_at", "up", "fov", "width", "height"}));
  validate_camera(scene.camera, r.path("camera"));

  const json& meshes = r.get("meshes");
  if (!meshes.is_array() || meshes.empty()) fail(r.path("meshes") + ": expected a non-empty array");
  for (size_t i = 0; i < meshes.size(); ++i)
    scene.meshes.push_back(read_mesh(ObjectReader(meshes[i], r.path("meshes") + "[" + std::to_string(i) + "]",
                                                  {"file", "transform", "default_kd"}),
                                     scene_dir, assets));
  if (r.has("quad_lights")) {
    const json& quads = r.get("quad_lights");
    if (!quads.is_array()) fail(r.path("quad_lights") + ": expected an array");
    for (size_t i = 0; i < quads.size(); ++i)
      scene.quad_lights.push_back(read_quad(ObjectReader(quads[i], r.path("quad_lights") + "[" + std::to_string(i) + "]",
                                                         {"corner", "edge_u", "edge_v", "radiance"})));
  }
  if (r.has("camera_path")) {
    const json& keys = r.get("camera_path");
    if (!keys.is_array()) fail(r.path("camera_path") + ": expected an array of keyframes");
    for (size_t i = 0; i < keys.size(); ++i) {
      ObjectReader key(keys[i], r.path("camera_path") + "[" + std::to_string(i) + "]", {"eye", "look_at", "up"});
      CameraKey k{key.vec3("eye"), key.vec3("look_at"), key.vec3("up", Vec3{0, 1, 0})};
      validate_camera(k.apply(scene.camera), r.path("camera_path") + "[" + std::to_string(i) + "]");
      scene.camera_path.push_back(k);
    }
  }
  if (r.has("sun")) scene.sun = read_sun(ObjectReader(r.get("sun"), r.path("sun"), {"direction", "angular_radius_deg", "radiance"}));
  if (r.has("sky")) {
    ObjectReader sky(r.get("sky"), r.path("sky"), {"radiance"});
    scene.sky = sky.vec3("radiance");
    require_nonnegative(scene.sky, sky.path("radiance"));
  }
  if (r.has("render")) scene.render = read_render(ObjectReader(r.get("render"), r.path("render"), render_fields()));
  validate_render_settings(scene.render, r.path("render"));
  return scene;
}

}  // namespace

SceneDesc parse_scene_desc(const std::string& text, const std::filesystem::path& name,
                           const AssetPaths& assets) {
  // Every message becomes "FILE: [line L, column C: ]field.path: problem", with the place of
  // the field where the text holds it.
  try {
    return parse_checked(text, name, assets);
  } catch (const FieldError& e) {
    fail(name.string() + ": " + placed(text, e.at, e.occurrence, e.what()));
  } catch (const InputError& e) {
    const std::string message = e.what();
    fail(name.string() + ": " + placed(text, message.substr(0, message.find(": ")), 0, message));
  }
}

SceneDesc load_scene_desc(const std::filesystem::path& file, const AssetPaths& assets) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail(file.string() + ": is a folder, not a scene file");
  if (!std::filesystem::exists(file, ec)) fail(file.string() + ": scene file not found");
  if (!std::filesystem::is_regular_file(file, ec)) fail(file.string() + ": not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file.string() + ": cannot open scene file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(file.string() + ": cannot read scene file");
  return parse_scene_desc(text.str(), file, assets);
}

}  // namespace icr
