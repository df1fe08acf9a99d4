/*
 * json_reader.cpp: see json_reader.h.
 */
#include "scene/json_reader.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace icr {
namespace {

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

}  // namespace

// "camera: unknown field "lookat" (did you mean "look_at"?)", at the first unknown field (or
// with the valid fields listed when none is close); a few further ones are named after it
// ("; also unknown: ...").
void ObjectReader::check_unknown_fields() const {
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


json parse_strict_json(const std::string& text) {
  CheckingSax checker(text);
  if (!json::sax_parse(text, &checker) && checker.problem.empty()) fail("malformed JSON");
  if (!checker.duplicate.empty()) throw FieldError(checker.problem, checker.duplicate, 1);  // at its second place
  if (!checker.problem.empty()) fail(checker.problem);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // the check above should have caught it
    fail(std::string("malformed JSON: ") + e.what());
  }
}

// "line L, column C: message" where the text holds the field at `at`, else the message.
std::string placed(const std::string& text, const std::string& at, int occurrence, const std::string& message) {
  const auto offset = position_of(text, at, occurrence);
  return offset ? line_column(text, *offset) + ": " + message : message;
}


}  // namespace icr
