/*
 * json_reader.h: a strict reader of JSON files that people write: a first pass refuses syntax
 * errors, numbers that overflow and duplicate keys, each with its line, column and field path;
 * ObjectReader then reads one object's fields, refusing unknown ones with the field they
 * probably misspell ("camera: unknown field "lookat" (did you mean "look_at"?)"), missing
 * required ones and mistyped values. Messages name the field path; placed() adds where the text
 * holds it.
 */
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/math.h"

namespace icr {

// Ordered: objects keep the file's order of fields, so the first unknown field is the first written.
using json = nlohmann::ordered_json;

// A problem with the field at path `at` (which the message need not start with: "camera:
// unknown field "lookat"" is at camera.lookat); parse_scene_desc gives its line and column.
// `occurrence` 1 is the second place the path is written (for duplicate fields).
struct FieldError : InputError {
  FieldError(const std::string& message, std::string at_, int occurrence_ = 0)
      : InputError(one_line(message)), at(std::move(at_)), occurrence(occurrence_) {}
  std::string at;
  int occurrence;
};
[[noreturn]] inline void fail_at(const std::string& at, const std::string& message) { throw FieldError(message, at); }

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
  void check_unknown_fields() const;

  const json& object_;
  std::string where_;
  std::vector<std::string> fields_;
};


// The text parsed after the strict first pass: throws FieldError (a duplicate field, at its
// second place) or InputError ("malformed JSON at line L, column C: ...").
json parse_strict_json(const std::string& text);

// "line L, column C: message" where the text holds the field at `at` (`occurrence` 0: its first
// place), else the message.
std::string placed(const std::string& text, const std::string& at, int occurrence, const std::string& message);

}  // namespace icr
