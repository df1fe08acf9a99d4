/*
 * options.cpp: see options.h.
 */
#include "cli/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace icr::cli {
namespace {

// Number validators whose messages say what is wrong ("'abc' is not an integer") instead of
// CLI11's "Value abc not in range"; CLI11 prefixes the option name.
CLI::Validator int_in(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
        long long v = 0;
        const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range) return "'" + text + "' is out of range " + range;
        if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return "'" + text + "' is not an integer";
        if (v < lo || v > hi) return text + " is out of range " + range;
        return std::string();
      },
      "INT in " + range, "int_in");
}

CLI::Validator finite_in(double lo, double hi) {
  const std::string range = "[" + short_number(lo) + ", " + short_number(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (end == begin || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lo || v > hi) return text + " is out of range " + range;
        return std::string();
      },
      "NUMBER in " + range, "finite_in");
}

}  // namespace

std::string short_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

namespace {

// The settings' options whose --help rank is in [from, to), in that order.
std::vector<std::pair<const SettingSpec*, const SettingOption*>> setting_options(int from, int to) {
  std::vector<std::pair<const SettingSpec*, const SettingOption*>> found;
  for (const SettingSpec& spec : render_setting_table())
    for (const SettingOption& option : spec.options)
      if (option.rank >= from && option.rank < to) found.push_back({&spec, &option});
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.second->rank < b.second->rank; });
  return found;
}

// The options of the settings ranked in [from, to): a flag; a number checked against its range;
// or one of a choice's names.
void add_setting_options(CLI::App& render, Options& o, int from, int to) {
  CLI::Option* previous = nullptr;
  for (const auto& [spec, option] : setting_options(from, to)) {
    SettingInput& input = o.settings[option->flag];
    CLI::Option* added = nullptr;
    if (option->is_flag) {
      added = render.add_flag(option->flag, input.flag, option->help);
    } else if (spec->kind == SettingKind::integer) {
      added = render.add_option(option->flag, input.integer, option->help)
                  ->check(int_in((long long)option->lo, (long long)option->hi));
    } else if (spec->kind == SettingKind::unsigned_integer) {
      added = render.add_option(option->flag, input.unsigned_integer, option->help)
                  ->check(int_in((long long)option->lo, (long long)option->hi));
    } else if (spec->kind == SettingKind::real) {
      added = render.add_option(option->flag, input.real, option->help)->check(finite_in(option->lo, option->hi));
    } else {
      added = render.add_option(option->flag, input.choice, option->help)
                  ->check(CLI::IsMember(std::vector<std::string>(spec->choices.begin(), spec->choices.end())));
    }
    if (option->excludes_previous && previous) added->excludes(previous);
    previous = added;
  }
}

// The value an option gave, as its setting's set() takes it.
double input_value(const SettingSpec& spec, const SettingOption& option, const SettingInput& input) {
  if (option.is_flag) return option.flag_value;
  if (input.integer) return double(*input.integer);
  if (input.unsigned_integer) return double(*input.unsigned_integer);
  if (input.real) return *input.real;
  for (size_t i = 0; i < spec.choices.size(); ++i)
    if (input.choice == spec.choices[i]) return double(i);
  fail(std::string(option.flag) + ": unknown value '" + input.choice + "'");  // CLI11 checked it
}

}  // namespace

void add_render_options(CLI::App& render, Options& o) {
  render.add_option("scene", o.scene, "scene file (JSON), or a glTF file (.gltf, .glb) rendered alone")->required();
  render.add_option("--camera", o.camera, "a glTF file's camera by name (default: its first)");
  render.add_option("-o,--output", o.output, "output image (.exr, .png or .hdr)")->required();
  render.add_option("--threads", o.threads, "TBB threads, may exceed the cores (default: every core; 1 with --cache tra)")->check(int_in(1, 4096));
  add_setting_options(render, o, 0, 100);
  render.add_option("--width", o.width, "image width in pixels")->check(int_in(1, 16384));
  render.add_option("--height", o.height, "image height in pixels")->check(int_in(1, 16384));
  render.add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  render.add_option("--stats", o.stats, "write statistics as JSON");
  render.add_flag("--quiet", o.quiet, "no progress or notes on stderr");
  add_setting_options(render, o, 100, 300);
  render.add_option("--cache", o.cache, "cache variant: tra, lck, lw or wf (default)")->check(CLI::IsMember({"tra", "lck", "lw", "wf"}));
  auto* deterministic = render.add_flag("--deterministic", o.deterministic,
                                        "the same image, records and cache for any --threads and --cache, run after run");
  render.add_flag("--free", o.free, "threads share records the moment they exist, not reproducible (default)")->excludes(deterministic);
  add_setting_options(render, o, 300, 400);
  render.add_option("--frames", o.frames, "frames to render; the cache lives on between them")->check(int_in(1, 100000));
  render.add_flag("--orbit", o.orbit, "animate a 360-degree orbit of the eye around the look-at point");
  render.add_option("--video", o.video, "encode the frames to a video with ffmpeg");
  render.add_option("--cache-in", o.cache_in, "start from a saved irradiance cache");
  render.add_option("--cache-out", o.cache_out, "save the irradiance cache after the last frame");
  render.add_option("--record-rays", o.record_rays, "log every ray cast (for perf/raylimit)");
  render.add_option("--tile", o.tile, "tile size in pixels (default " + std::to_string(kDefaultTile) + ")")
      ->check(int_in(1, 4096));
  render.add_option("--cache-mb", o.cache_mb, "irradiance cache memory cap in MiB (default " + std::to_string(kDefaultCacheMiB) + ")")
      ->check(int_in(1, 1 << 20));
}

void apply_overrides(const Options& o, SceneDesc& desc) {
  if (o.width) desc.camera.width = *o.width;
  if (o.height) desc.camera.height = *o.height;
  // One side given: the camera's aspect ratio (a glTF camera's) sets the other.
  if (desc.aspect > 0 && o.width && !o.height)
    desc.camera.height = std::clamp(int(std::lround(*o.width / desc.aspect)), 1, 16384);
  if (desc.aspect > 0 && o.height && !o.width)
    desc.camera.width = std::clamp(int(std::lround(*o.height * desc.aspect)), 1, 16384);
  RenderSettings& r = desc.render;
  auto given = [&](const SettingSpec& spec) {
    for (const SettingOption& option : spec.options) {
      const auto it = o.settings.find(option.flag);
      if (it != o.settings.end() && it->second.given()) return true;
    }
    return false;
  };
  for (const bool late : {false, true})
    for (const SettingSpec& spec : render_setting_table())
      for (const SettingOption& option : spec.options) {
        const auto it = o.settings.find(option.flag);
        if (option.late != late || it == o.settings.end() || !it->second.given()) continue;
        (option.set ? option.set : spec.set)(r, input_value(spec, option, it->second));
      }
  for (const SettingSpec& spec : render_setting_table()) {
    if (!spec.cross_check) continue;
    const auto with = std::find_if(render_setting_table().begin(), render_setting_table().end(),
                                   [&](const SettingSpec& s) { return std::string(s.key) == spec.cross_with; });
    if (!given(spec) && !(with != render_setting_table().end() && given(*with))) continue;
    const std::string problem = spec.cross_check(r);
    if (!problem.empty()) fail(problem);
  }
  // The options are range-checked by CLI11; this catches combinations with the scene file.
  with_context(o.scene + " with the command-line options:", [&] {
    validate_camera(desc.camera, "camera");
    validate_render_settings(desc.render, "render");
  });
}

}  // namespace icr::cli
