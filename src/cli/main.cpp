/*
 * main.cpp: the icrender command.
 *
 *   icrender render SCENE.json -o OUT.{exr,png,hdr} [--threads N] [--spp N] [--width W --height H]
 *            [--assets DIR]... [--stats FILE.json] [--quiet] [--gi none|ic|path] [--bounces B]
 *            [--rays-per-record N] [--accuracy A] [--min-spacing PX] [--max-spacing PX]
 *            [--overture | --no-overture] [--cache tra|lck|lw|wf] [--tile N] [--cache-mb N]
 *
 * Every failure prints one line "icrender: error: ..." naming the file, field or option, and
 * exits non-zero without writing an image.
 */
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/version.h>

#include "render/image_io.h"
#include "render/renderer.h"
#include "scene/assets.h"
#include "scene/error.h"

namespace {
using namespace icr;

struct Options {
  std::string scene, output, stats, gi, cache = "wf";
  std::vector<std::string> assets;
  int threads = 1;
  std::optional<int> spp, width, height, bounces, rays_per_record, light_samples;
  std::optional<float> accuracy, min_spacing, max_spacing;
  bool overture = false, no_overture = false, quiet = false;
  int tile = 16;
  int cache_mb = 4096;
  std::optional<uint32_t> seed;
};

const CLI::Validator kFinite(
    [](std::string& text) {
      try {
        const double v = std::stod(text);
        if (!std::isfinite(v)) return std::string("value must be a finite number");
      } catch (...) {
        return std::string("value is not a number: ") + text;
      }
      return std::string();
    },
    "FINITE", "finite");

std::string version_line() {
  return std::string("icrender ") + ICRENDER_VERSION + " (Embree " + std::to_string(RTC_VERSION_MAJOR) + "." +
         std::to_string(RTC_VERSION_MINOR) + "." + std::to_string(RTC_VERSION_PATCH) + ", oneTBB " +
         TBB_VERSION_STRING + ", OpenImageIO " + OIIO_VERSION_STRING + ")";
}

void apply_overrides(const Options& o, SceneDesc& desc) {
  if (o.width) desc.camera.width = *o.width;
  if (o.height) desc.camera.height = *o.height;
  RenderSettings& r = desc.render;
  if (o.spp) (r.gi == GiMode::path || o.gi == "path" ? r.path_spp : r.spp) = *o.spp;
  if (!o.gi.empty()) {
    if (o.gi == "none") r.gi = GiMode::none;
    else if (o.gi == "ic") r.gi = GiMode::ic;
    else if (o.gi == "path") r.gi = GiMode::path;
    else fail("--gi: unknown mode '" + o.gi + "' (expected none, ic or path)");
  }
  if (o.bounces) r.bounces = *o.bounces;
  if (o.rays_per_record) r.rays_per_record = *o.rays_per_record;
  if (o.light_samples) r.light_samples = *o.light_samples;
  if (o.accuracy) r.accuracy = *o.accuracy;
  if (o.min_spacing) r.min_spacing_px = *o.min_spacing;
  if (o.max_spacing) r.max_spacing_px = *o.max_spacing;
  if (o.seed) r.seed = *o.seed;
  if (o.overture) r.overture = true;
  if (o.no_overture) r.overture = false;
  validate_camera(desc.camera, "options (--width/--height)");
  validate_render_settings(desc.render, "options (render)");
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int run_render(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  check_output_path(o.output);
  const CacheVariant variant = parse_cache_variant(o.cache);
  const AssetPaths assets(o.assets);
  SceneDesc desc = load_scene_desc(o.scene, assets);
  apply_overrides(o, desc);
  if (variant == CacheVariant::tra && o.threads > 1)
    fail("--cache tra: the traditional cache is single-threaded; use --threads 1 or another variant");
  const Scene scene = load_scene(desc);
  RenderStats stats;
  stats.load_s = seconds_since(t0);
  if (!o.quiet) {
    if (!scene.report.unsupported.empty()) {
      std::string terms;
      for (const auto& t : scene.report.unsupported) terms += (terms.empty() ? "" : ", ") + t;
      std::cerr << "icrender: note: unsupported MTL terms ignored: " << terms << "\n";
    }
    if (scene.report.degenerate_skipped)
      std::cerr << "icrender: note: skipped " << scene.report.degenerate_skipped << " degenerate triangles\n";
  }

  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  tbb::task_arena arena(o.threads);
  RenderOptions options;
  options.threads = o.threads;
  options.cache = variant;
  options.tile = o.tile;
  options.cache_max_bytes = size_t(o.cache_mb) << 20;
  options.progress = !o.quiet;
  Film film;
  arena.execute([&] {
    Renderer renderer(scene, options);
    if (renderer.lights().empty())
      std::cerr << "icrender: warning: " << o.scene << ": the scene has no light; the image will be black\n";
    film = renderer.render_frame(stats);
  });
  const auto t_write = std::chrono::steady_clock::now();
  write_image(o.output, film);
  stats.write_s = seconds_since(t_write);
  if (!o.stats.empty()) write_stats(o.stats, stats_to_json(stats));
  if (!o.quiet)
    std::cerr << "icrender: wrote " << o.output << " (" << film.width << "x" << film.height << ", "
              << stats.render_s << " s render, " << stats.totals.records_created << " records)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icrender: global illumination through a shared irradiance cache"};
  app.set_version_flag("--version", version_line());
  app.require_subcommand(1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("icrender: error: ") + e.what() + "\n"; });
  Options o;
  CLI::App* render = app.add_subcommand("render", "render a scene file to an image");
  render->add_option("scene", o.scene, "scene file (JSON)")->required();
  render->add_option("-o,--output", o.output, "output image (.exr, .png or .hdr)")->required();
  render->add_option("--threads", o.threads, "TBB threads (may exceed the cores)")->check(CLI::Range(1, 4096));
  render->add_option("--spp", o.spp, "camera samples per pixel")->check(CLI::Range(1, 65536));
  render->add_option("--width", o.width, "image width in pixels")->check(CLI::Range(1, 16384));
  render->add_option("--height", o.height, "image height in pixels")->check(CLI::Range(1, 16384));
  render->add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  render->add_option("--stats", o.stats, "write statistics as JSON");
  render->add_flag("--quiet", o.quiet, "no progress or notes on stderr");
  render->add_option("--gi", o.gi, "indirect light: none, ic (default) or path")->check(CLI::IsMember({"none", "ic", "path"}));
  render->add_option("--bounces", o.bounces, "indirect diffuse bounces (default 1)")->check(CLI::Range(0, 16));
  render->add_option("--rays-per-record", o.rays_per_record, "hemisphere rays per record (default 512)")->check(CLI::Range(16, 65536));
  render->add_option("--light-samples", o.light_samples, "area-light samples per camera sample")->check(CLI::Range(1, 4096));
  render->add_option("--accuracy", o.accuracy, "Ward's accuracy a (default 0.2)")->check(kFinite & CLI::Range(1e-4, 2.0));
  render->add_option("--min-spacing", o.min_spacing, "smallest record radius, pixels")->check(kFinite & CLI::Range(1e-3, 1e5));
  render->add_option("--max-spacing", o.max_spacing, "largest record radius, pixels")->check(kFinite & CLI::Range(1e-3, 1e5));
  auto* ov = render->add_flag("--overture", o.overture, "prime the cache at low resolution first (default)");
  render->add_flag("--no-overture", o.no_overture, "skip the overture pass")->excludes(ov);
  render->add_option("--cache", o.cache, "cache variant: tra, lck, lw or wf (default)")->check(CLI::IsMember({"tra", "lck", "lw", "wf"}));
  render->add_option("--seed", o.seed, "seed of every random stream (default 0)");
  render->add_option("--tile", o.tile, "tile size in pixels (default 16)")->check(CLI::Range(1, 4096));
  render->add_option("--cache-mb", o.cache_mb, "irradiance cache memory cap in MiB (default 4096)")->check(CLI::Range(1, 1 << 20));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return run_render(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "icrender: error: %s\n", e.what());
  } catch (const CacheFull& e) {
    std::fprintf(stderr, "icrender: error: %s (raise --cache-mb)\n", e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "icrender: error: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "icrender: error: %s\n", e.what());
  }
  return 1;
}
