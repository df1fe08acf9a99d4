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
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>
#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <tbb/version.h>

#include <sys/resource.h>
#include <unistd.h>

#include "cache/cache_file.h"
#include "render/animation.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "render/stats.h"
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
  bool overture = false, no_overture = false, no_gradients = false, quiet = false;
  int tile = 16;
  int cache_mb = 4096;
  std::optional<uint32_t> seed;
  int frames = 1;
  bool orbit = false;
  std::string video, cache_in, cache_out;
};

// Number validators whose messages say what is wrong ("'abc' is not an integer") instead of
// CLI11's "Value abc not in range"; CLI11 prefixes the option name.
CLI::Validator int_in(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
        long long v = 0;
        const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range) return "'" + text + "' is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return "'" + text + "' is not an integer";
        if (v < lo || v > hi) return text + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        return std::string();
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "int_in");
}

std::string short_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (end == begin || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lo || v > hi) return text + " is out of range [" + short_number(lo) + ", " + short_number(hi) + "]";
        return std::string();
      },
      "NUMBER in [" + short_number(lo) + ", " + short_number(hi) + "]", "finite_in");
}

std::string version_line() {
  return std::string("icrender ") + ICRENDER_VERSION + " (Embree " + std::to_string(RTC_VERSION_MAJOR) + "." +
         std::to_string(RTC_VERSION_MINOR) + "." + std::to_string(RTC_VERSION_PATCH) + ", oneTBB " +
         TBB_VERSION_STRING + ", OpenImageIO " + OIIO_VERSION_STRING + ")";
}

void apply_overrides(const Options& o, SceneDesc& desc) {
  if (o.width) desc.camera.width = *o.width;
  if (o.height) desc.camera.height = *o.height;
  RenderSettings& r = desc.render;
  if (!o.gi.empty()) {
    if (o.gi == "none") r.gi = GiMode::none;
    else if (o.gi == "ic") r.gi = GiMode::ic;
    else if (o.gi == "path") r.gi = GiMode::path;
    else fail("--gi: unknown mode '" + o.gi + "' (expected none, ic or path)");
  }
  if (o.spp) (r.gi == GiMode::path ? r.path_spp : r.spp) = *o.spp;  // after --gi: the final mode decides
  if (o.bounces) r.bounces = *o.bounces;
  if (o.rays_per_record) r.rays_per_record = *o.rays_per_record;
  if (o.light_samples) r.light_samples = *o.light_samples;
  if (o.accuracy) r.accuracy = *o.accuracy;
  if (o.min_spacing) r.min_spacing_px = *o.min_spacing;
  if (o.max_spacing) r.max_spacing_px = *o.max_spacing;
  if (o.overture) r.overture = true;
  if (o.no_overture) r.overture = false;
  if (o.no_gradients) r.gradients = false;
  if (o.seed) r.seed = *o.seed;
  if ((o.min_spacing || o.max_spacing) && !(r.max_spacing_px >= r.min_spacing_px))
    fail("--min-spacing/--max-spacing: the largest record radius (" + short_number(r.max_spacing_px) +
         ") is below the smallest (" + short_number(r.min_spacing_px) + ")");
  // The options are range-checked by CLI11; this catches combinations with the scene file.
  try {
    validate_camera(desc.camera, "camera");
    validate_render_settings(desc.render, "render");
  } catch (const InputError& e) {
    fail(o.scene + " with the command-line options: " + e.what());
  }
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Encodes the numbered frames with ffmpeg (checked to exist before rendering).
void encode_video(const Options& o, const std::vector<std::filesystem::path>& frames) {
  const auto first = frames.front();
  std::string pattern = first.string();
  const auto at = pattern.rfind("_0001");
  if (at != std::string::npos) pattern.replace(at, 5, "_%04d");
  const std::string command = "ffmpeg -loglevel error -y -framerate 25 -i '" + pattern +
                              "' -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '" + o.video + "'";
  if (std::system(command.c_str()) != 0) fail("--video " + o.video + ": ffmpeg failed");
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Everything that can be checked is checked before the render starts and before anything is
// written: the output and --stats paths, the options, the scene file, the meshes, materials and
// textures. The image is written only after a complete render, the statistics after the image.
int run_render(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  check_output_path(o.output);
  if (!o.stats.empty()) {
    check_writable_file(o.stats, "--stats");
    std::error_code ec;
    if (std::filesystem::weakly_canonical(o.stats, ec) == std::filesystem::weakly_canonical(o.output, ec))
      fail("--stats " + o.stats + ": same file as the output image");
  }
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

  if (!o.video.empty() && std::system("command -v ffmpeg >/dev/null 2>&1") != 0)
    fail("--video " + o.video + ": ffmpeg is not installed (apt-get install ffmpeg)");
  if (o.frames > 1 && o.output.find('%') != std::string::npos) fail("-o " + o.output + ": '%' is not allowed");
  if ((!o.cache_in.empty() || !o.cache_out.empty()) && desc.render.gi != GiMode::ic)
    fail(std::string(o.cache_in.empty() ? "--cache-out" : "--cache-in") + ": needs --gi ic");
  if (!o.cache_out.empty()) check_writable_file(o.cache_out, "--cache-out");

  RenderOptions options;
  options.threads = o.threads;
  options.cache = variant;
  options.tile = o.tile;
  options.cache_max_bytes = size_t(o.cache_mb) << 20;
  options.progress = !o.quiet && isatty(STDERR_FILENO);  // a progress line only on a terminal
  Renderer renderer(scene, options);  // runs its frames in an arena of options.threads
  if (renderer.lights().empty())
    std::cerr << "icrender: warning: " << o.scene << ": the scene has no light; the image will be black\n";
  const uint64_t fingerprint = scene_fingerprint(scene);
  if (!o.cache_in.empty()) {
    const uint64_t loaded = load_cache(o.cache_in, *renderer.cache(), fingerprint, desc.render.accuracy);
    if (!o.quiet) std::cerr << "icrender: loaded " << loaded << " records from " << o.cache_in << "\n";
  }

  // Frames: the camera moves (orbit or keyframes), the cache lives on.
  const bool moving = o.orbit || !desc.camera_path.empty();
  nlohmann::json frames = nlohmann::json::array();
  std::vector<std::filesystem::path> written;
  double later_frames_seconds = 0;
  Film film;
  for (int f = 0; f < o.frames; ++f) {
    if (moving) renderer.set_camera(camera_for_frame(desc, f, o.frames, o.orbit));
    RenderStats frame;
    film = renderer.render_frame(frame);
    const auto t_write = std::chrono::steady_clock::now();
    const auto path = frame_path(o.output, f, o.frames);
    write_image(path, film);
    written.push_back(path);
    stats.write_s += seconds_since(t_write);
    add_frame(stats, frame);
    frames.push_back(frame_to_json(f, frame));
    if (f > 0) later_frames_seconds += frame.render_s;
  }
  if (!o.cache_out.empty()) save_cache(o.cache_out, renderer.cache()->global(), fingerprint);
  if (!o.video.empty()) encode_video(o, written);
  if (!o.stats.empty()) {
    nlohmann::json j = stats_to_json(stats);
    j["peak_rss_mb"] = peak_rss_mb();
    if (o.frames > 1) {
      j["frames"] = frames;
      j["mean_fps_2_to_f"] = later_frames_seconds > 0 ? double(o.frames - 1) / later_frames_seconds : 0.0;
    }
    try {
      write_stats(o.stats, j);
    } catch (...) {  // a failed run leaves no image behind
      std::error_code ec;
      for (const auto& path : written) std::filesystem::remove(path, ec);
      throw;
    }
  }
  if (!o.quiet)
    std::cerr << "icrender: wrote " << (o.frames > 1 ? std::to_string(o.frames) + " frames to " : "")
              << written.back().string() << " (" << film.width << "x" << film.height << ", " << stats.render_s
              << " s render, " << stats.totals.records_created << " records)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icrender: global illumination through a shared irradiance cache"};
  app.set_version_flag("--version", version_line());
  app.require_subcommand(1);
  // One line per parse error. CLI11's own "simple" message adds a "Run with --help" line.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    std::string what = e.what();
    for (const char* prefix : {"The following arguments were not expected: ", "The following argument was not expected: "})
      if (what.rfind(prefix, 0) == 0) what = "unknown option or argument: " + what.substr(std::strlen(prefix)) + " (see --help)";
    return "icrender: error: " + one_line(what) + "\n";
  });
  Options o;
  CLI::App* render = app.add_subcommand("render", "render a scene file to an image");
  render->add_option("scene", o.scene, "scene file (JSON)")->required();
  render->add_option("-o,--output", o.output, "output image (.exr, .png or .hdr)")->required();
  render->add_option("--threads", o.threads, "TBB threads (may exceed the cores)")->check(int_in(1, 4096));
  render->add_option("--spp", o.spp, "camera samples per pixel")->check(int_in(1, 65536));
  render->add_option("--width", o.width, "image width in pixels")->check(int_in(1, 16384));
  render->add_option("--height", o.height, "image height in pixels")->check(int_in(1, 16384));
  render->add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  render->add_option("--stats", o.stats, "write statistics as JSON");
  render->add_flag("--quiet", o.quiet, "no progress or notes on stderr");
  render->add_option("--gi", o.gi, "indirect light: none, ic (default) or path")->check(CLI::IsMember({"none", "ic", "path"}));
  render->add_option("--bounces", o.bounces, "indirect diffuse bounces (default 1)")->check(int_in(0, 16));
  render->add_option("--rays-per-record", o.rays_per_record, "hemisphere rays per record (default 512)")->check(int_in(16, 65536));
  render->add_option("--light-samples", o.light_samples, "area-light samples per camera sample")->check(int_in(1, 4096));
  render->add_option("--accuracy", o.accuracy, "Ward's accuracy a (default 0.25)")->check(finite_in(1e-4, 2.0));
  render->add_option("--min-spacing", o.min_spacing, "smallest record radius, pixels")->check(finite_in(1e-3, 1e5));
  render->add_option("--max-spacing", o.max_spacing, "largest record radius, pixels")->check(finite_in(1e-3, 1e5));
  auto* ov = render->add_flag("--overture", o.overture, "prime the cache at low resolution first (default)");
  render->add_flag("--no-overture", o.no_overture, "skip the overture pass")->excludes(ov);
  render->add_flag("--no-gradients", o.no_gradients, "interpolate records without their gradients");
  render->add_option("--cache", o.cache, "cache variant: tra, lck, lw or wf (default)")->check(CLI::IsMember({"tra", "lck", "lw", "wf"}));
  render->add_option("--seed", o.seed, "seed of every random stream (default 0)")->check(int_in(0, 4294967295LL));
  render->add_option("--frames", o.frames, "frames to render; the cache lives on between them")->check(int_in(1, 100000));
  render->add_flag("--orbit", o.orbit, "animate a 360-degree orbit of the eye around the look-at point");
  render->add_option("--video", o.video, "encode the frames to a video with ffmpeg");
  render->add_option("--cache-in", o.cache_in, "start from a saved irradiance cache");
  render->add_option("--cache-out", o.cache_out, "save the irradiance cache after the last frame");
  render->add_option("--tile", o.tile, "tile size in pixels (default 16)")->check(int_in(1, 4096));
  render->add_option("--cache-mb", o.cache_mb, "irradiance cache memory cap in MiB (default 4096)")->check(int_in(1, 1 << 20));
  if (argc >= 2 && argv[1][0] != '-' && std::strcmp(argv[1], "render") != 0) {
    std::fprintf(stderr, "icrender: error: unknown command '%s' (expected: render; see --help)\n",
                 one_line(argv[1]).c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // 0 for --help and --version
  }
  try {
    return run_render(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "icrender: error: %s\n", one_line(e.what()).c_str());
  } catch (const CacheFull& e) {
    std::fprintf(stderr, "icrender: error: --cache-mb %d: %s; raise --cache-mb\n", o.cache_mb, one_line(e.what()).c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "icrender: error: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "icrender: error: %s\n", one_line(e.what()).c_str());
  } catch (...) {
    std::fprintf(stderr, "icrender: error: unexpected failure\n");
  }
  return 1;
}
