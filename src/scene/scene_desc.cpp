/*
 * scene_desc.cpp: see scene_desc.h. A small strict reader over nlohmann::json names every
 * missing, mistyped or unknown field with its path, e.g. "cornell.json: camera.fov: ...".
 */
#include "scene/scene_desc.h"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/assets.h"
#include "core/error.h"

namespace icr {
namespace {
using nlohmann::json;

constexpr int kMaxImageSide = 16384;

// Reads the fields of one JSON object; finish() rejects any field nobody asked for.
// `where` is the field path of the object ("camera", "meshes[0]"); empty for the top level.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object_.is_object()) fail((where_.empty() ? std::string("top level") : where_) + ": expected an object");
  }
  bool has(const char* key) {
    seen_.insert(key);
    return object_.contains(key);
  }
  const json& get(const char* key) {
    if (!has(key)) fail(path(key) + ": required field is missing");
    return object_.at(key);
  }
  std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }

  float number(const char* key, std::optional<float> fallback = std::nullopt) {
    if (fallback && !has(key)) return *fallback;
    return as_number(get(key), path(key));
  }
  int integer(const char* key, int fallback) {
    if (!has(key)) return fallback;
    const json& v = object_.at(key);
    if (!v.is_number_integer()) fail(path(key) + ": expected an integer");
    // Unsigned first: a huge unsigned value read as long long would wrap around.
    const bool in_range = v.is_number_unsigned() ? v.get<unsigned long long>() <= 1000000000ULL
                                                 : v.get<long long>() >= -1000000000LL &&
                                                       v.get<long long>() <= 1000000000LL;
    if (!in_range) fail(path(key) + ": integer out of range");
    return int(v.get<long long>());
  }
  bool boolean(const char* key, bool fallback) {
    if (!has(key)) return fallback;
    const json& v = object_.at(key);
    if (!v.is_boolean()) fail(path(key) + ": expected true or false");
    return v.get<bool>();
  }
  std::string string(const char* key) {
    const json& v = get(key);
    if (!v.is_string()) fail(path(key) + ": expected a string");
    return v.get<std::string>();
  }
  Vec3 vec3(const char* key, std::optional<Vec3> fallback = std::nullopt) {
    if (fallback && !has(key)) return *fallback;
    return as_vec3(get(key), path(key));
  }
  void finish() const {
    for (const auto& [key, value] : object_.items())
      if (!seen_.count(key)) fail(path(key) + ": unknown field");
  }

  static float as_number(const json& v, const std::string& where) {
    if (!v.is_number()) fail(where + ": expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where + ": number is not finite");
    if (std::fabs(d) > 1e30) fail(where + ": number out of range (magnitude above 1e30)");
    return float(d);
  }
  static Vec3 as_vec3(const json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 3) fail(where + ": expected an array of 3 numbers");
    return {as_number(v[0], where + "[0]"), as_number(v[1], where + "[1]"), as_number(v[2], where + "[2]")};
  }

 private:
  const json& object_;
  std::string where_;
  std::set<std::string> seen_;
};

void require_nonnegative(Vec3 v, const std::string& where) {
  if (v.x < 0 || v.y < 0 || v.z < 0) fail(where + ": must not be negative");
}

CameraDesc read_camera(ObjectReader r) {
  CameraDesc c;
  c.eye = r.vec3("eye");
  c.look_at = r.vec3("look_at");
  c.up = r.vec3("up", Vec3{0, 1, 0});
  c.vfov_deg = r.number("fov");
  c.width = r.integer("width", 600);
  c.height = r.integer("height", 400);
  r.finish();
  return c;
}

Transform read_transform(ObjectReader r) {
  Transform t;
  if (r.has("scale")) {
    const json& s = r.get("scale");
    t.scale = s.is_number() ? Vec3(ObjectReader::as_number(s, r.path("scale")))
                            : ObjectReader::as_vec3(s, r.path("scale"));
    if (t.scale.x == 0 || t.scale.y == 0 || t.scale.z == 0) fail(r.path("scale") + ": must not be zero");
  }
  t.rotate_deg = r.vec3("rotate_deg", Vec3{0, 0, 0});
  t.translate = r.vec3("translate", Vec3{0, 0, 0});
  r.finish();
  return t;
}

MeshDesc read_mesh(ObjectReader r, const std::filesystem::path& scene_dir, const AssetPaths& assets) {
  MeshDesc m;
  const std::string file = r.string("file");
  m.path = assets.resolve(file, scene_dir, r.path("file"));
  if (r.has("transform")) m.transform = read_transform(ObjectReader(r.get("transform"), r.path("transform")));
  if (r.has("default_kd")) {
    m.default_kd = r.vec3("default_kd");
    require_nonnegative(*m.default_kd, r.path("default_kd"));
    if (max_component(*m.default_kd) >= 1.0f) fail(r.path("default_kd") + ": albedo must be below 1");
  }
  r.finish();
  return m;
}

QuadLightDesc read_quad(ObjectReader r) {
  QuadLightDesc q;
  q.corner = r.vec3("corner");
  q.edge_u = r.vec3("edge_u");
  q.edge_v = r.vec3("edge_v");
  q.radiance = r.vec3("radiance");
  require_nonnegative(q.radiance, r.path("radiance"));
  const float area = length(cross(q.edge_u, q.edge_v));
  if (!(area > 0)) fail(r.path("edge_u") + ": the quad has zero area");
  if (!std::isfinite(area) || !is_finite(q.corner + q.edge_u + q.edge_v))
    fail(r.path("edge_u") + ": the quad is too large");
  r.finish();
  return q;
}

SunDesc read_sun(ObjectReader r) {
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
  r.finish();
  return s;
}

GiMode parse_gi(const std::string& name, const std::string& where) {
  if (name == "none") return GiMode::none;
  if (name == "ic") return GiMode::ic;
  if (name == "path") return GiMode::path;
  fail(where + ": unknown gi mode '" + name + "' (expected none, ic or path)");
}

RenderSettings read_render(ObjectReader r) {
  RenderSettings s;
  s.spp = r.integer("spp", s.spp);
  s.light_samples = r.integer("light_samples", s.light_samples);
  if (r.has("gi")) s.gi = parse_gi(r.string("gi"), r.path("gi"));
  s.bounces = r.integer("bounces", s.bounces);
  s.rays_per_record = r.integer("rays_per_record", s.rays_per_record);
  s.accuracy = r.number("accuracy", s.accuracy);
  s.min_spacing_px = r.number("min_spacing", s.min_spacing_px);
  s.max_spacing_px = r.number("max_spacing", s.max_spacing_px);
  s.overture = r.boolean("overture", s.overture);
  s.gradients = r.boolean("gradients", s.gradients);
  s.path_spp = r.integer("path_spp", s.path_spp);
  r.finish();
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
    fail(where + ".fov: field of view must be in (0, 180) degrees, got " + std::to_string(c.vfov_deg));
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
  if (s.spp < 1 || s.spp > 65536) fail(where + ".spp: must be in [1, 65536]");
  if (s.light_samples < 1 || s.light_samples > 4096) fail(where + ".light_samples: must be in [1, 4096]");
  if (s.bounces < 0 || s.bounces > 16) fail(where + ".bounces: must be in [0, 16]");
  if (s.rays_per_record < 16 || s.rays_per_record > 65536) fail(where + ".rays_per_record: must be in [16, 65536]");
  if (!(s.accuracy > 0 && s.accuracy <= 2)) fail(where + ".accuracy: must be in (0, 2]");
  if (!(s.min_spacing_px > 0)) fail(where + ".min_spacing: must be positive");
  if (!(s.max_spacing_px >= s.min_spacing_px) || s.max_spacing_px > 1e5f)
    fail(where + ".max_spacing: must be at least min_spacing and below 1e5");
  if (s.path_spp < 1 || s.path_spp > 1 << 20) fail(where + ".path_spp: must be in [1, 1048576]");
}

namespace {

// 1-based line and column of byte `offset` in `text`.
std::string line_column(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  size_t line = 1, line_start = 0;
  for (size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') ++line, line_start = i + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}

// A first pass over the text that only checks it: syntax errors, numbers that overflow a double
// (JSON has no NaN or infinity, but 1e999 parses) and duplicate keys (which nlohmann::json would
// silently collapse), each with its line and the field path it occurs in.
class CheckingSax : public nlohmann::json_sax<json> {
 public:
  explicit CheckingSax(const std::string& text) : text_(text) {}
  std::string problem;  // empty while the text is fine

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t v, const string_t& token) override {
    if (!std::isfinite(v)) {
      problem = where() + ": number " + token + " is out of range";
      return false;
    }
    return value();
  }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    frames_.push_back({false, 0, {}, {}});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) {
      problem = where() + ": duplicate field";
      return false;
    }
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return value();
  }
  bool start_array(std::size_t) override {
    frames_.push_back({true, 0, {}, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return value();
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    std::string what = ex.what();
    if (ex.id == 406) {  // number overflow: no position in nlohmann's message
      const auto q = what.find('\'');
      const std::string token = q == std::string::npos ? "" : what.substr(q);
      problem = line_column(text_, position == 0 ? 0 : position - 1) + ": " + where() + ": number " + token +
                " is out of range";
      return false;
    }
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
    const auto at = what.find(" at line ");
    what = at != std::string::npos ? what.substr(at + 4) : line_column(text_, position) + ": " + what;
    const std::string near = where();
    problem = "malformed JSON at " + what + (near.empty() ? "" : " (in " + near + ")");
    return false;
  }

 private:
  struct Frame {
    bool array;
    size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  std::string where() const {
    std::string path;
    for (const Frame& f : frames_) {
      if (f.array) path += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty() || !f.keys.empty()) path += (path.empty() ? "" : ".") + f.key;
    }
    return path.empty() ? std::string("top level") : path;
  }
  const std::string& text_;
  std::vector<Frame> frames_;
};

SceneDesc parse_checked(const std::string& text, const std::filesystem::path& name, const AssetPaths& assets) {
  CheckingSax checker(text);
  if (!json::sax_parse(text, &checker) && checker.problem.empty()) fail("malformed JSON");
  if (!checker.problem.empty()) fail(checker.problem);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // the check above should have caught it
    fail(std::string("malformed JSON: ") + e.what());
  }
  SceneDesc scene;
  scene.file = name;
  const auto scene_dir = name.parent_path().empty() ? std::filesystem::path(".") : name.parent_path();
  ObjectReader r(root, "");
  scene.camera = read_camera(ObjectReader(r.get("camera"), r.path("camera")));
  validate_camera(scene.camera, r.path("camera"));

  const json& meshes = r.get("meshes");
  if (!meshes.is_array() || meshes.empty()) fail(r.path("meshes") + ": expected a non-empty array");
  for (size_t i = 0; i < meshes.size(); ++i)
    scene.meshes.push_back(read_mesh(ObjectReader(meshes[i], r.path("meshes") + "[" + std::to_string(i) + "]"),
                                     scene_dir, assets));
  if (r.has("quad_lights")) {
    const json& quads = r.get("quad_lights");
    if (!quads.is_array()) fail(r.path("quad_lights") + ": expected an array");
    for (size_t i = 0; i < quads.size(); ++i)
      scene.quad_lights.push_back(read_quad(ObjectReader(quads[i], r.path("quad_lights") + "[" + std::to_string(i) + "]")));
  }
  if (r.has("camera_path")) {
    const json& keys = r.get("camera_path");
    if (!keys.is_array()) fail(r.path("camera_path") + ": expected an array of keyframes");
    for (size_t i = 0; i < keys.size(); ++i) {
      ObjectReader key(keys[i], r.path("camera_path") + "[" + std::to_string(i) + "]");
      CameraKey k{key.vec3("eye"), key.vec3("look_at"), key.vec3("up", Vec3{0, 1, 0})};
      key.finish();
      validate_camera(k.apply(scene.camera), r.path("camera_path") + "[" + std::to_string(i) + "]");
      scene.camera_path.push_back(k);
    }
  }
  if (r.has("sun")) scene.sun = read_sun(ObjectReader(r.get("sun"), r.path("sun")));
  if (r.has("sky")) {
    ObjectReader sky(r.get("sky"), r.path("sky"));
    scene.sky = sky.vec3("radiance");
    require_nonnegative(scene.sky, sky.path("radiance"));
    sky.finish();
  }
  if (r.has("render")) scene.render = read_render(ObjectReader(r.get("render"), r.path("render")));
  validate_render_settings(scene.render, r.path("render"));
  r.finish();
  return scene;
}

}  // namespace

SceneDesc parse_scene_desc(const std::string& text, const std::filesystem::path& name,
                           const AssetPaths& assets) {
  // Every message becomes "FILE: [line L, column C: ]field.path: problem".
  try {
    return parse_checked(text, name, assets);
  } catch (const InputError& e) {
    fail(name.string() + ": " + e.what());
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
