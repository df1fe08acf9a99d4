/*
 * scene_desc.cpp: see scene_desc.h. A small strict reader over nlohmann::json names every
 * missing, mistyped or unknown field with its path and, where the file holds it, its line and
 * column: "cornell.json: line 3, column 5: camera: unknown field "lookat" (did you mean
 * "look_at"?)". All messages leave through parse_scene_desc, which adds the file and the place.
 */
#include "scene/scene_desc.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <stdexcept>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/format.h"
#include "scene/assets.h"

namespace icr {
namespace {
// Ordered: objects keep the file's order of fields, so the first unknown field is the first written.
using json = nlohmann::ordered_json;

constexpr int kMaxImageSide = 16384;

// A problem with the field at path `at` (which the message need not start with: "camera:
// unknown field "lookat"" is at camera.lookat); parse_scene_desc gives its line and column.
// `occurrence` 1 is the second place the path is written (for duplicate fields).
struct FieldError : InputError {
  FieldError(const std::string& message, std::string at_, int occurrence_ = 0)
      : InputError(one_line(message)), at(std::move(at_)), occurrence(occurrence_) {}
  std::string at;
  int occurrence;
};
[[noreturn]] void fail_at(const std::string& at, const std::string& message) { throw FieldError(message, at); }

// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive.
size_t edit_distance(const std::string& a, const std::string& b) {
  auto lower = [](char c) { return char(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      const bool same = lower(a[i - 1]) == lower(b[j - 1]);
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same ? 0 : 1)});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The field of `fields` that `key` most probably misspells, or empty: the nearest by edit
// distance within about a third of the longer name ("lookat", "radiace", "mesh"), or one whose
// name contains the other ("fov_deg" for fov, "radiance_rgb" for radiance).
std::string closest_field(const std::string& key, const std::vector<std::string>& fields) {
  if (key.size() > 64) return "";  // not a misspelling; and the distance table stays small
  auto lower = [](std::string t) {
    for (auto& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  std::string best;
  size_t best_distance = std::string::npos;
  for (const auto& field : fields) {
    const size_t d = edit_distance(key, field);
    const size_t limit = std::max<size_t>(1, std::max(key.size(), field.size()) / 3);
    const std::string& shorter = key.size() < field.size() ? key : field;
    const std::string& longer = key.size() < field.size() ? field : key;
    const bool contained = shorter.size() >= 3 && lower(longer).find(lower(shorter)) != std::string::npos;
    if ((d <= limit || contained) && d < best_distance) best = field, best_distance = d;
  }
  return best;
}

// A field name in quotes, as JSON writes it; cut short when absurdly long.
std::string quoted(const std::string& key) {
  constexpr size_t kLongest = 64;
  const std::string shown = key.size() > kLongest ? key.substr(0, kLongest) + "..." : key;
  return json(shown).dump(-1, ' ', false, json::error_handler_t::replace);
}

// Reads the fields of one JSON object. `where` is the field path of the object ("camera",
// "meshes[0]"); empty for the top level. `fields` are the fields valid there: any other is
// refused at once, before a missing required field, naming the field it probably misspells.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string where, std::vector<std::string> fields)
      : object_(object), where_(std::move(where)), fields_(std::move(fields)) {
    if (!object_.is_object()) fail(place() + ": expected an object");
    check_unknown_fields();
  }
  bool has(const char* key) const {
    if (std::find(fields_.begin(), fields_.end(), key) == fields_.end())
      throw std::logic_error(std::string("ObjectReader: field ") + key + " not declared for " + place());
    return object_.contains(key);
  }
  const json& get(const char* key) const {
    if (!has(key)) fail(path(key) + ": required field is missing");
    return object_.at(key);
  }
  std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  std::string place() const { return where_.empty() ? std::string("top level") : where_; }

  float number(const char* key, std::optional<float> fallback = std::nullopt) const {
    if (fallback && !has(key)) return *fallback;
    return as_number(get(key), path(key));
  }
  int integer(const char* key, int fallback) const {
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
  bool boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const json& v = object_.at(key);
    if (!v.is_boolean()) fail(path(key) + ": expected true or false");
    return v.get<bool>();
  }
  std::string string(const char* key) const {
    const json& v = get(key);
    if (!v.is_string()) fail(path(key) + ": expected a string");
    return v.get<std::string>();
  }
  Vec3 vec3(const char* key, std::optional<Vec3> fallback = std::nullopt) const {
    if (fallback && !has(key)) return *fallback;
    return as_vec3(get(key), path(key));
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
  // "camera: unknown field "lookat" (did you mean "look_at"?)", at the first unknown field (or
  // with the valid fields listed when none is close); a few further ones are named after it
  // ("; also unknown: ...").
  void check_unknown_fields() const {
    constexpr size_t kNamed = 5;
    std::vector<std::string> unknown;
    std::string first;
    size_t count = 0;
    for (const auto& [key, value] : object_.items()) {
      if (std::find(fields_.begin(), fields_.end(), key) != fields_.end()) continue;
      if (count++ == 0) first = key;
      if (unknown.size() == kNamed) continue;
      const std::string near = closest_field(key, fields_);
      unknown.push_back(quoted(key) + (near.empty() ? "" : " (did you mean " + quoted(near) + "?)"));
    }
    if (unknown.empty()) return;
    std::string message = place() + ": unknown field " + unknown[0];
    if (unknown[0].find("did you mean") == std::string::npos) {
      std::string valid;
      for (const auto& f : fields_) valid += (valid.empty() ? "" : ", ") + f;
      message += " (valid fields here: " + valid + ")";
    }
    for (size_t i = 1; i < unknown.size(); ++i) message += (i == 1 ? "; also unknown: " : ", ") + unknown[i];
    if (count > unknown.size()) message += " and " + std::to_string(count - unknown.size()) + " more";
    fail_at(path(first), message);
  }

  const json& object_;
  std::string where_;
  std::vector<std::string> fields_;
};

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

GiMode parse_gi(const std::string& name, const std::string& where) {
  if (name == "none") return GiMode::none;
  if (name == "ic") return GiMode::ic;
  if (name == "path") return GiMode::path;
  fail(where + ": unknown gi mode '" + name + "' (expected none, ic or path)");
}

}  // namespace

ErrorMetric parse_error_metric(const std::string& name, const std::string& where) {
  if (name == "ward") return ErrorMetric::ward;
  if (name == "hessian") return ErrorMetric::hessian;
  fail(where + ": unknown error metric '" + name + "' (expected ward or hessian)");
}

const char* error_metric_name(ErrorMetric metric) { return metric == ErrorMetric::hessian ? "hessian" : "ward"; }

LookupMode parse_lookup_mode(const std::string& name, const std::string& where) {
  if (name == "walk") return LookupMode::walk;
  if (name == "sample") return LookupMode::sample;
  if (name == "pixel") return LookupMode::pixel;
  fail(where + ": unknown lookup mode '" + name + "' (expected walk, sample or pixel)");
}

namespace {

RenderSettings read_render(const ObjectReader& r) {
  RenderSettings s;
  s.spp = r.integer("spp", s.spp);
  s.light_samples = r.integer("light_samples", s.light_samples);
  if (r.has("gi")) s.gi = parse_gi(r.string("gi"), r.path("gi"));
  s.bounces = r.integer("bounces", s.bounces);
  s.rays_per_record = r.integer("rays_per_record", s.rays_per_record);
  if (r.has("accuracy")) s.accuracy = r.number("accuracy", 0);
  if (r.has("error_metric")) s.error_metric = parse_error_metric(r.string("error_metric"), r.path("error_metric"));
  s.min_spacing_px = r.number("min_spacing", s.min_spacing_px);
  s.max_spacing_px = r.number("max_spacing", s.max_spacing_px);
  s.overture = r.boolean("overture", s.overture);
  s.gradients = r.boolean("gradients", s.gradients);
  s.path_spp = r.integer("path_spp", s.path_spp);
  s.noise_threshold = r.number("noise_threshold", s.noise_threshold);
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
  if (s.spp < 1 || s.spp > 65536) fail(where + ".spp: must be in [1, 65536]");
  if (s.light_samples < 1 || s.light_samples > 4096) fail(where + ".light_samples: must be in [1, 4096]");
  if (s.bounces < 0 || s.bounces > 16) fail(where + ".bounces: must be in [0, 16]");
  if (s.rays_per_record < 16 || s.rays_per_record > 65536) fail(where + ".rays_per_record: must be in [16, 65536]");
  if (s.accuracy && !(*s.accuracy > 0 && *s.accuracy <= 2)) fail(where + ".accuracy: must be in (0, 2]");
  if (!(s.min_spacing_px > 0)) fail(where + ".min_spacing: must be positive");
  if (!(s.max_spacing_px >= s.min_spacing_px) || s.max_spacing_px > 1e5f)
    fail(where + ".max_spacing: must be at least min_spacing and below 1e5");
  if (s.path_spp < 1 || s.path_spp > 1 << 20) fail(where + ".path_spp: must be in [1, 1048576]");
  if (!(s.noise_threshold >= 0 && s.noise_threshold <= 1))
    fail(where + ".noise_threshold: must be in [0, 1] (0: every pixel takes spp samples)");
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

bool json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The offset just past the string that starts with the quote at `i` (or the end of the text).
size_t string_end(const std::string& text, size_t i) {
  for (size_t j = i + 1; j < text.size(); ++j) {
    if (text[j] == '\\') ++j;
    else if (text[j] == '"') return j + 1;
  }
  return text.size();
}

std::string decoded_key(const std::string& token) {
  if (token.find('\\') == std::string::npos) return token.substr(1, token.size() >= 2 ? token.size() - 2 : 0);
  try {
    return json::parse(token).get<std::string>();
  } catch (const json::exception&) {
    return token;
  }
}

// The byte offset where the field at `target` ("camera.fov", "camera.eye[1]") is written for the
// `occurrence`-th time (0: the first): its key, or for an array element its value. Text past a
// syntax error is walked through without harm. Iterative, so deep nesting costs no stack.
std::optional<size_t> position_of(const std::string& text, const std::string& target, int occurrence) {
  if (target.empty()) return std::nullopt;
  struct Frame {
    bool array;
    size_t index;
    size_t path_length;  // of `path` outside this container
  };
  std::vector<Frame> frames;
  std::string path;         // of the innermost container
  std::string member;       // ".key" (or "key" at the top) of the member whose key was read last
  size_t member_at = 0;
  bool expect_key = false;
  int seen = 0;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (json_space(c) || c == ':') {
      ++i;
    } else if (c == ',') {
      if (!frames.empty()) {
        if (frames.back().array) ++frames.back().index;
        else expect_key = true;
      }
      ++i;
    } else if (c == '}' || c == ']') {
      if (!frames.empty()) {
        path.resize(frames.back().path_length);
        frames.pop_back();
      }
      expect_key = false;
      ++i;
    } else if (c == '"' && expect_key) {
      const size_t end = string_end(text, i);
      member = (path.empty() ? "" : ".") + decoded_key(text.substr(i, end - i));
      member_at = i;
      expect_key = false;
      i = end;
    } else {  // a value starts here
      std::string segment;
      size_t at = i;
      if (!frames.empty()) {
        if (frames.back().array) segment = "[" + std::to_string(frames.back().index) + "]";
        else segment = member, at = member_at;
        if (path.size() + segment.size() == target.size() && target.compare(0, path.size(), path) == 0 &&
            target.compare(path.size(), segment.size(), segment) == 0 && seen++ == occurrence)
          return at;
      }
      if (c == '{' || c == '[') {
        frames.push_back({c == '[', 0, path.size()});
        path += segment;
        expect_key = c == '{';
        ++i;
      } else if (c == '"') {
        i = string_end(text, i);
      } else {
        while (i < text.size() && !json_space(text[i]) && text[i] != ',' && text[i] != '}' && text[i] != ']' &&
               text[i] != ':')
          ++i;
      }
    }
  }
  return std::nullopt;
}

// "line L, column C: message" where the text holds the field at `at`, else the message.
std::string placed(const std::string& text, const std::string& at, int occurrence, const std::string& message) {
  const auto offset = position_of(text, at, occurrence);
  return offset ? line_column(text, *offset) + ": " + message : message;
}

// A first pass over the text that only checks it: syntax errors, numbers that overflow a double
// (JSON has no NaN or infinity, but 1e999 parses) and duplicate keys (which nlohmann::json would
// silently collapse), each with its line and the field path it occurs in.
class CheckingSax : public nlohmann::json_sax<json> {
 public:
  explicit CheckingSax(const std::string& text) : text_(text) {}
  std::string problem;  // empty while the text is fine
  std::string duplicate;  // the path of a duplicate field (the problem), else empty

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
      duplicate = where();
      problem = duplicate + ": duplicate field";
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
  if (!checker.duplicate.empty()) throw FieldError(checker.problem, checker.duplicate, 1);  // at its second place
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
  if (r.has("render")) scene.render = read_render(ObjectReader(r.get("render"), r.path("render"),
                                                             {"spp", "light_samples", "gi", "bounces", "rays_per_record",
                                                              "accuracy", "error_metric", "min_spacing", "max_spacing", "overture",
                                                              "gradients", "path_spp", "noise_threshold"}));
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
