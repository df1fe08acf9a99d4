/*
 * render_settings.h: the render settings, each declared once, here: its field of RenderSettings
 * (type and default) and its entry in render_setting_table() (scene key, range and message, CLI
 * options with their help, --stats key). The scene reader (scene_desc.cpp), its list of valid
 * fields and their suggestions, the CLI options (cli/options.cpp) and --stats (render/stats.cpp)
 * are all made from the table, so adding a setting is a field, an entry and its use.
 *
 * Defaults are the fields' initialisers; the scene file's "render" block overrides them, then the
 * command line.
 */
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/defaults.h"
#include "core/format.h"

namespace icr {

enum class GiMode { none, ic, path };

// What sets a record's radius R: Ward's harmonic-mean distance (the paper's) or the Hessian
// bound (gi/hessian.h).
enum class ErrorMetric { ward, hessian };

// How a camera sample's hit looks up the cache (tasks/cached_indirect.h):
//   walk    every sample walks the octree (the paper's one cache read per sample);
//   sample  every sample interpolates, from its tile's gathered candidate set (the same hits,
//           misses and, to float summation order, values as the walk);
//   pixel   a pixel's later samples on the same surface take its last interpolated value where
//           that lookup's anchor record is valid at their own point too (cache/pixel_irradiance.h):
//           the same hits and misses, so the same records; values within a pixel's variation.
enum class LookupMode { walk, sample, pixel };

struct RenderSettings {
  int spp = 64;                   // camera samples per pixel (at most, with adaptive sampling)
  int light_samples = 1;          // area-light samples per camera sample
  GiMode gi = GiMode::ic;
  int bounces = 1;
  int rays_per_record = 512;
  // The record's radius R and the accuracy a that scales it (influence radius a R). The Hessian
  // radius is the default: at a = 0.4 its error is at most Ward's at a = 0.25 with about as many
  // records (perf/results/error_metric.md). Unset accuracy: the metric's default.
  ErrorMetric error_metric = ErrorMetric::hessian;
  std::optional<float> accuracy;
  // Influence radius clamp, in image pixels. The smallest is 3: with neighbour clamping a record's
  // small radius spreads to its neighbours; 1.5 made 1.9x sponza-sun's records. Against 1.5
  // without the clamp, 3 takes 5% more rays on sponza-sun and 3% fewer on classroom; 3.5 7% and
  // 13% fewer, but classroom's blotch error rises from 0.47 to 0.49-0.50 of f0df150's (issue 29).
  float min_spacing_px = 3.0f;
  float max_spacing_px = 20.0f;
  bool overture = true;
  bool gradients = true;          // false: interpolate without gradients (for comparisons)
  bool neighbour_clamp = true;    // false: records' radii not clamped by their neighbours' (neighbour_clamp.h)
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

// How a setting's value is written: a whole number (one that cannot be negative), a real number,
// true/false, or one of names.
enum class SettingKind { integer, unsigned_integer, real, boolean, choice };

// A command-line option that sets a setting: one that takes a value (range-checked in [lo, hi]
// for numbers, one of the setting's choices otherwise), or a flag that stores `flag_value`.
struct SettingOption {
  const char* flag;               // "--noise-threshold"
  int rank;                       // its place in --help (cli/options.cpp says where each range goes)
  std::string help;
  double lo = 0, hi = 0;          // a number's range
  bool is_flag = false;
  double flag_value = 0;
  bool excludes_previous = false;  // it cannot be given with the option listed before it
  // Stores the value where the scene file's does not go (nullptr: the setting's set).
  void (*set)(RenderSettings&, double) = nullptr;
  bool late = false;              // applied after every other option (it depends on them)
};

struct SettingSpec {
  const char* key;                // the scene file's key in "render" (and the name in messages)
  bool in_scene;                  // false: set from the command line only
  SettingKind kind;
  void (*set)(RenderSettings&, double);  // stores a value (a choice: its index in `choices`)
  std::vector<const char*> choices = {};  // a choice's names, in the enum's order
  const char* noun = "";          // a choice's name in "unknown gi mode 'x'"
  bool (*valid)(const RenderSettings&) = nullptr;  // the rule every source of the value must keep
  std::string rule = {};          // what `valid` asks, as its message says it
  std::vector<SettingOption> options = {};
  // A rule between this setting and `cross_with` that the command line must keep when it sets
  // either: the message, or empty while the values agree.
  const char* cross_with = nullptr;
  std::string (*cross_check)(const RenderSettings&) = nullptr;
  const char* stats_key = nullptr;  // JSON pointer in --stats ("/image/spp"); nullptr: not reported
  double (*stats_value)(const RenderSettings&) = nullptr;  // a number, or a choice's index
};

// "must be in [lo, hi]": the rule of a whole number's range.
inline std::string range_rule(long long lo, long long hi) {
  return "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

// Every setting, in the order the scene reader takes them and lists them as valid fields.
inline const std::vector<SettingSpec>& render_setting_table() {
  using S = RenderSettings;
  const S d;  // the defaults, for the help
  static const std::vector<SettingSpec> table = {
      {"spp", true, SettingKind::integer, [](S& s, double v) { s.spp = int(v); }, {}, "",
       [](const S& s) { return s.spp >= 1 && s.spp <= 65536; }, range_rule(1, 65536),
       {{"--spp", 10, "camera samples per pixel, the most a pixel takes with adaptive sampling (default " +
                          std::to_string(d.spp) + ")", 1, 65536, false, 0, false,
         // After --gi: the final mode decides which count it sets.
         [](S& s, double v) { s.samples_per_pixel() = int(v); }, true}},
       nullptr, nullptr, "/image/spp", [](const S& s) { return double(s.samples_per_pixel()); }},
      {"light_samples", true, SettingKind::integer, [](S& s, double v) { s.light_samples = int(v); }, {}, "",
       [](const S& s) { return s.light_samples >= 1 && s.light_samples <= 4096; }, range_rule(1, 4096),
       {{"--light-samples", 150, "area-light samples per camera sample", 1, 4096}}},
      {"gi", true, SettingKind::choice, [](S& s, double v) { s.gi = GiMode(int(v)); }, {"none", "ic", "path"}, "gi mode",
       nullptr, "", {{"--gi", 110, "indirect light: none, ic (default) or path"}}},
      {"bounces", true, SettingKind::integer, [](S& s, double v) { s.bounces = int(v); }, {}, "",
       [](const S& s) { return s.bounces >= 0 && s.bounces <= 16; }, range_rule(0, 16),
       {{"--bounces", 120, "indirect diffuse bounces (default " + std::to_string(d.bounces) + ")", 0, 16}}},
      {"rays_per_record", true, SettingKind::integer, [](S& s, double v) { s.rays_per_record = int(v); }, {}, "",
       [](const S& s) { return s.rays_per_record >= 16 && s.rays_per_record <= 65536; }, range_rule(16, 65536),
       {{"--rays-per-record", 130, "hemisphere rays per record (default " + std::to_string(d.rays_per_record) + ")", 16,
         65536}}},
      {"accuracy", true, SettingKind::real, [](S& s, double v) { s.accuracy = float(v); }, {}, "",
       [](const S& s) { return !s.accuracy || (*s.accuracy > 0 && *s.accuracy <= 2); }, "must be in (0, 2]",
       {{"--accuracy", 160, "accuracy a: records reach a R (default " + number_text(kDefaultHessianAccuracy, 6) +
                                " with --error-metric hessian, " + number_text(kDefaultAccuracy, 6) + " with ward)",
         1e-4, 2.0}},
       nullptr, nullptr, "/accuracy",
       // The float 0.4, not 0.4000000059604645.
       [](const S& s) { return std::round(double(s.accuracy_in_use()) * 1e6) / 1e6; }},
      {"error_metric", true, SettingKind::choice, [](S& s, double v) { s.error_metric = ErrorMetric(int(v)); },
       {"ward", "hessian"}, "error metric", nullptr, "",
       {{"--error-metric", 170,
         "what sets a record's radius R: hessian (a second-order bound, default) or ward (the harmonic-mean distance, "
         "the paper's)"}},
       nullptr, nullptr, "/error_metric", [](const S& s) { return double(int(s.error_metric)); }},
      {"min_spacing", true, SettingKind::real, [](S& s, double v) { s.min_spacing_px = float(v); }, {}, "",
       [](const S& s) { return s.min_spacing_px > 0; }, "must be positive",
       {{"--min-spacing", 180, "smallest record radius, pixels", 1e-3, 1e5}}},
      {"max_spacing", true, SettingKind::real, [](S& s, double v) { s.max_spacing_px = float(v); }, {}, "",
       [](const S& s) { return s.max_spacing_px >= s.min_spacing_px && s.max_spacing_px <= 1e5f; },
       "must be at least min_spacing and below 1e5", {{"--max-spacing", 190, "largest record radius, pixels", 1e-3, 1e5}},
       "min_spacing",
       [](const S& s) {
         if (s.max_spacing_px >= s.min_spacing_px) return std::string();
         return "--min-spacing/--max-spacing: the largest record radius (" + number_text(s.max_spacing_px, 6) +
                ") is below the smallest (" + number_text(s.min_spacing_px, 6) + ")";
       }},
      {"overture", true, SettingKind::boolean, [](S& s, double v) { s.overture = v != 0; }, {}, "", nullptr, "",
       {{"--overture", 200, "prime the cache at low resolution first (default)", 0, 0, true, 1},
        {"--no-overture", 201, "skip the overture pass", 0, 0, true, 0, true}}},
      {"gradients", true, SettingKind::boolean, [](S& s, double v) { s.gradients = v != 0; }, {}, "", nullptr, "",
       {{"--no-gradients", 210, "interpolate records without their gradients", 0, 0, true, 0}}},
      {"neighbour_clamp", true, SettingKind::boolean, [](S& s, double v) { s.neighbour_clamp = v != 0; }, {}, "", nullptr,
       "", {{"--no-neighbour-clamp", 211, "records' radii not clamped by their neighbours' (Krivanek et al. 2006)", 0, 0, true, 0}}},
      {"path_spp", true, SettingKind::integer, [](S& s, double v) { s.path_spp = int(v); }, {}, "",
       [](const S& s) { return s.path_spp >= 1 && s.path_spp <= 1 << 20; }, range_rule(1, 1 << 20)},
      {"noise_threshold", true, SettingKind::real, [](S& s, double v) { s.noise_threshold = float(v); }, {}, "",
       [](const S& s) { return s.noise_threshold >= 0 && s.noise_threshold <= 1; },
       "must be in [0, 1] (0: every pixel takes spp samples)",
       {{"--noise-threshold", 140,
         "adaptive sampling: a pixel stops once its relative standard error on screen (sRGB) is at most T (--spp is then the most it "
         "takes; default " + number_text(d.noise_threshold, 6) + "; 0: every pixel takes --spp)",
         0, 1}},
       nullptr, nullptr, "/image/noise_threshold", [](const S& s) { return double(s.noise_threshold); }},
      {"lookups", false, SettingKind::choice, [](S& s, double v) { s.lookups = LookupMode(int(v)); },
       {"walk", "sample", "pixel"}, "lookup mode", nullptr, "",
       {{"--lookups", 220,
         "camera samples' cache lookups: pixel (a pixel's samples on one surface share its lookup, default), "
         "sample (each interpolates from its tile's candidate set) or walk (each walks the octree, the paper's)"},
        {"--walk-lookups", 221, "the same as --lookups walk", 0, 0, true, double(int(LookupMode::walk)), true}}},
      {"seed", false, SettingKind::unsigned_integer, [](S& s, double v) { s.seed = uint32_t(v); }, {}, "", nullptr, "",
       {{"--seed", 300, "seed of every random stream (default " + std::to_string(d.seed) + ")", 0, 4294967295.0}}},
  };
  return table;
}

}  // namespace icr
