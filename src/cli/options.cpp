/*
 * options.cpp: see options.h.
 */
#include "cli/options.h"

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

GiMode parse_gi_mode(const std::string& name) {
  if (name == "none") return GiMode::none;
  if (name == "ic") return GiMode::ic;
  if (name == "path") return GiMode::path;
  fail("--gi: unknown mode '" + name + "' (expected none, ic or path)");
}

void add_render_options(CLI::App& render, Options& o) {
  const RenderSettings defaults;  // the help names the defaults where they are set
  render.add_option("scene", o.scene, "scene file (JSON)")->required();
  render.add_option("-o,--output", o.output, "output image (.exr, .png or .hdr)")->required();
  render.add_option("--threads", o.threads, "TBB threads, may exceed the cores (default: every core; 1 with --cache tra)")->check(int_in(1, 4096));
  render.add_option("--spp", o.spp, "camera samples per pixel, the most a pixel takes with adaptive sampling (default " +
                                        std::to_string(defaults.spp) + ")")->check(int_in(1, 65536));
  render.add_option("--width", o.width, "image width in pixels")->check(int_in(1, 16384));
  render.add_option("--height", o.height, "image height in pixels")->check(int_in(1, 16384));
  render.add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  render.add_option("--stats", o.stats, "write statistics as JSON");
  render.add_flag("--quiet", o.quiet, "no progress or notes on stderr");
  render.add_option("--gi", o.gi, "indirect light: none, ic (default) or path")->check(CLI::IsMember({"none", "ic", "path"}));
  render.add_option("--bounces", o.bounces, "indirect diffuse bounces (default " + std::to_string(defaults.bounces) + ")")->check(int_in(0, 16));
  render.add_option("--rays-per-record", o.rays_per_record, "hemisphere rays per record (default " + std::to_string(defaults.rays_per_record) + ")")->check(int_in(16, 65536));
  render.add_option("--noise-threshold", o.noise_threshold,
                    "adaptive sampling: a pixel stops once its relative standard error on screen (sRGB) is at most T "
                    "(--spp is then the most it takes; default " + short_number(defaults.noise_threshold) +
                    "; 0: every pixel takes --spp)")
      ->check(finite_in(0, 1));
  render.add_option("--light-samples", o.light_samples, "area-light samples per camera sample")->check(int_in(1, 4096));
  render.add_option("--accuracy", o.accuracy, "accuracy a: records reach a R (default " + short_number(kDefaultHessianAccuracy) +
                                                  " with --error-metric hessian, " + short_number(kDefaultAccuracy) + " with ward)")
      ->check(finite_in(1e-4, 2.0));
  render.add_option("--error-metric", o.error_metric,
                    "what sets a record's radius R: hessian (a second-order bound, default) or ward (the harmonic-mean distance, the paper's)")
      ->check(CLI::IsMember({"ward", "hessian"}));
  render.add_option("--min-spacing", o.min_spacing, "smallest record radius, pixels")->check(finite_in(1e-3, 1e5));
  render.add_option("--max-spacing", o.max_spacing, "largest record radius, pixels")->check(finite_in(1e-3, 1e5));
  auto* overture = render.add_flag("--overture", o.overture, "prime the cache at low resolution first (default)");
  render.add_flag("--no-overture", o.no_overture, "skip the overture pass")->excludes(overture);
  render.add_flag("--no-gradients", o.no_gradients, "interpolate records without their gradients");
  auto* lookups = render.add_option("--lookups", o.lookups,
                    "camera samples' cache lookups: pixel (a pixel's samples on one surface share its lookup, default), "
                    "sample (each interpolates from its tile's candidate set) or walk (each walks the octree, the paper's)")
      ->check(CLI::IsMember({"walk", "sample", "pixel"}));
  render.add_flag("--walk-lookups", o.walk_lookups, "the same as --lookups walk")->excludes(lookups);
  render.add_option("--cache", o.cache, "cache variant: tra, lck, lw or wf (default)")->check(CLI::IsMember({"tra", "lck", "lw", "wf"}));
  auto* deterministic = render.add_flag("--deterministic", o.deterministic,
                                        "the same image, records and cache for any --threads and --cache, run after run");
  render.add_flag("--free", o.free, "threads share records the moment they exist, not reproducible (default)")->excludes(deterministic);
  render.add_option("--seed", o.seed, "seed of every random stream (default " + std::to_string(defaults.seed) + ")")->check(int_in(0, 4294967295LL));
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
  RenderSettings& r = desc.render;
  if (!o.gi.empty()) r.gi = parse_gi_mode(o.gi);
  if (o.spp) r.samples_per_pixel() = *o.spp;  // after --gi: the final mode decides
  if (o.bounces) r.bounces = *o.bounces;
  if (o.rays_per_record) r.rays_per_record = *o.rays_per_record;
  if (o.light_samples) r.light_samples = *o.light_samples;
  if (o.noise_threshold) r.noise_threshold = *o.noise_threshold;
  if (o.accuracy) r.accuracy = *o.accuracy;
  if (!o.error_metric.empty()) r.error_metric = parse_error_metric(o.error_metric, "--error-metric");
  if (o.min_spacing) r.min_spacing_px = *o.min_spacing;
  if (o.max_spacing) r.max_spacing_px = *o.max_spacing;
  if (o.overture) r.overture = true;
  if (o.no_overture) r.overture = false;
  if (o.no_gradients) r.gradients = false;
  if (!o.lookups.empty()) r.lookups = parse_lookup_mode(o.lookups, "--lookups");
  if (o.walk_lookups) r.lookups = LookupMode::walk;
  if (o.seed) r.seed = *o.seed;
  if ((o.min_spacing || o.max_spacing) && !(r.max_spacing_px >= r.min_spacing_px))
    fail("--min-spacing/--max-spacing: the largest record radius (" + short_number(r.max_spacing_px) +
         ") is below the smallest (" + short_number(r.min_spacing_px) + ")");
  // The options are range-checked by CLI11; this catches combinations with the scene file.
  with_context(o.scene + " with the command-line options:", [&] {
    validate_camera(desc.camera, "camera");
    validate_render_settings(desc.render, "render");
  });
}

}  // namespace icr::cli
