/*
 * render_command.cpp: see render_command.h.
 *
 * Everything that can be checked is checked before the render starts and before anything is
 * written: the output and --stats paths, the options, the scene file, the meshes, materials and
 * textures. The images are written only after complete renders, the statistics last.
 */
#include "cli/render_command.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <exception>
#include <iostream>
#include <optional>
#include <string_view>

#include <sys/resource.h>
#include <tbb/info.h>
#include <unistd.h>

#include "cache/cache_file.h"
#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/image_codec.h"
#include "film/image_io.h"
#include "render/animation.h"
#include "render/cluster.h"
#include "render/renderer.h"
#include "render/stats.h"
#include "scene/assets.h"
#include "scene/gltf.h"
#include "scene/texture_loads.h"

namespace icr::cli {
namespace {
namespace fs = std::filesystem;

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void check_output_files(const Options& o) {
  with_context("-o", [&] { check_output_path(o.output); });
  if (o.frames > 1 && o.output.find('%') != std::string::npos) fail("-o " + o.output + ": '%' is not allowed");
  if (!o.stats.empty()) {
    with_context("--stats", [&] { check_writable_file(o.stats); });
    std::error_code ec;
    if (fs::weakly_canonical(o.stats, ec) == fs::weakly_canonical(o.output, ec))
      fail("--stats " + o.stats + ": same file as the output image");
  }
  if (!o.cache_out.empty()) with_context("--cache-out", [&] { check_writable_file(o.cache_out); });
  if (!o.record_rays.empty()) with_context("--record-rays", [&] { check_writable_file(o.record_rays); });
  if (!o.video.empty() && std::system("command -v ffmpeg >/dev/null 2>&1") != 0)
    fail("--video " + o.video + ": ffmpeg is not installed (apt-get install ffmpeg, or ./setup.sh --extras)");
}

void check_combinations(const Options& o, const SceneDesc& desc, CacheVariant variant) {
  if (o.threads)
    check_threads(variant, *o.threads, "--cache " + std::string(variant_name(variant)) + ": ", "use --threads 1 or another variant");
  if ((!o.cache_in.empty() || !o.cache_out.empty()) && desc.render.gi != GiMode::ic)
    fail(std::string(o.cache_in.empty() ? "--cache-out" : "--cache-in") + ": needs --gi ic");
}

void print_load_notes(const Scene& scene) {
  if (!scene.report.unsupported.empty()) {
    std::string terms;
    for (const auto& t : scene.report.unsupported) terms += (terms.empty() ? "" : "; ") + t;
    std::cerr << "icrender: note: unsupported material terms ignored: " << terms << "\n";
  }
  if (scene.report.degenerate_skipped)
    std::cerr << "icrender: note: skipped " << scene.report.degenerate_skipped << " degenerate triangles\n";
}

// A warning about the scene, once: on stderr unless --quiet, and in --stats "warnings".
void warn(const Options& o, RenderStats& stats, const std::string& warning) {
  stats.warnings.push_back(o.scene + ": " + warning);
  if (!o.quiet) std::cerr << "icrender: warning: " << stats.warnings.back() << "\n";
}

// --deterministic when given; free otherwise. Determinism costs render time, most where mirrors
// and glossy surfaces make most records in the final pass, whose tiles cannot share them
// (perf/determinism): too much for it to be the default.
bool deterministic_mode(const Options& o) { return o.deterministic && !o.free; }

// ICRENDER_RENDER_ALONE set to anything but "" or "0": the render waits for the image module.
bool render_alone() {
  const char* alone = std::getenv("ICRENDER_RENDER_ALONE");
  return alone && *alone && std::string_view(alone) != "0";
}

// --threads when given. Otherwise every core TBB may use (its default concurrency, which follows
// the process's affinity mask), shared among the ranks mpirun started on this node; and 1 for
// the traditional cache, which is single-threaded.
int thread_count(const Options& o, CacheVariant variant) {
  if (o.threads) return *o.threads;
  if (max_threads(variant)) return max_threads(variant);
  return std::max(1, tbb::info::default_concurrency() / processes_on_this_machine());
}

RenderOptions render_options(const Options& o, CacheVariant variant, Cluster& cluster) {
  RenderOptions options;
  options.cluster = &cluster;
  options.threads = thread_count(o, variant);
  options.cache = variant;
  options.tile = o.tile;
  options.cache_max_bytes = size_t(o.cache_mb) << 20;
  options.progress = !o.quiet && cluster.root() && isatty(STDERR_FILENO);  // a progress line only on a terminal
  options.deterministic = deterministic_mode(o);
  return options;
}

// Encodes the numbered frames with ffmpeg (checked to exist before rendering).
void encode_video(const Options& o, const std::vector<fs::path>& frames) {
  std::string pattern = frames.front().string();
  const auto at = pattern.rfind("_0001");
  if (at != std::string::npos) pattern.replace(at, 5, "_%04d");
  const std::string command = "ffmpeg -loglevel error -y -framerate 25 -i '" + pattern +
                              "' -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '" + o.video + "'";
  if (std::system(command.c_str()) != 0) fail("--video " + o.video + ": ffmpeg failed");
}

// What the frames left behind: the images written so far, per-frame statistics.
struct FramesOutput {
  std::vector<fs::path> written;
  nlohmann::json frames = nlohmann::json::array();
  double later_frames_seconds = 0;  // frames 2..F, for the mean FPS
  Film last;
};

// Frames: the camera moves (orbit or keyframes), the cache lives on.
void render_frames(const Options& o, const SceneDesc& desc, Renderer& renderer, RenderStats& stats, FramesOutput& out) {
  const bool moving = o.orbit || !desc.camera_path.empty();
  for (int f = 0; f < o.frames; ++f) {
    if (moving) renderer.set_camera(camera_for_frame(desc, f, o.frames, o.orbit));
    RenderStats frame;
    out.last = renderer.render_frame(frame);
    add_frame(stats, frame);
    if (!renderer.cluster().root()) continue;  // the frame was assembled on rank 0
    const auto t_write = Clock::now();
    const auto path = frame_path(o.output, f, o.frames);
    with_context("-o", [&] { write_image(path, out.last); });
    out.written.push_back(path);
    stats.write_s += seconds_since(t_write);
    out.frames.push_back(frame_to_json(f, frame));
    if (f > 0) out.later_frames_seconds += frame.render_s;
  }
}

void write_run_stats(const Options& o, const RenderStats& stats, const FramesOutput& out) {
  nlohmann::json j = stats_to_json(stats);
  j["peak_rss_mb"] = peak_rss_mb();
  j["image_module"] = image_module_loaded();  // OpenImageIO loaded (core/image_codec.h)
  if (o.frames > 1) {
    j["frames"] = out.frames;
    j["mean_fps_2_to_f"] = out.later_frames_seconds > 0 ? double(o.frames - 1) / out.later_frames_seconds : 0.0;
  }
  with_context("--stats", [&] { write_stats(o.stats, j); });
}

// Removes the run's images unless it completes: a failed run leaves no image behind.
struct RemoveImagesUnlessDone {
  const std::vector<fs::path>* written = nullptr;
  bool done = false;
  ~RemoveImagesUnlessDone() {
    std::error_code ec;
    if (!done && written)
      for (const auto& path : *written) fs::remove(path, ec);
  }
};

// After a step every rank ran: if it failed anywhere, the lowest failing rank reports its
// error (naming its rank when there are several) and the others end quietly.
void settle(Cluster& cluster, const std::exception_ptr& error) {
  const int failing = cluster.first_failing_rank(error != nullptr);
  if (failing < 0) return;
  if (failing != cluster.rank()) throw QuietFailure{};
  if (cluster.size() == 1) std::rethrow_exception(error);
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    throw AgreedFailure("rank " + std::to_string(cluster.rank()) + ": " + e.what());
  }
}

// Every rank's exchange counters at rank 0 (empty for a lone process).
std::vector<ExchangeStats> gather_rank_stats(Cluster& cluster, const RenderStats& stats) {
  if (cluster.size() == 1) return {};
  ExchangeStats mine = cluster.exchange_stats();
  mine.rank = cluster.rank();
  mine.records_computed = stats.totals.records_created;
  return cluster.gather_stats(mine);
}

}  // namespace

int run_render(const Options& o, Cluster& cluster) {
  const auto t0 = Clock::now();
  // Everything that can fail on bad input, on every rank; then the ranks agree whether to go on.
  std::exception_ptr setup_error;
  CacheVariant variant = CacheVariant::wf;
  SceneDesc desc;
  Scene scene;
  std::optional<ImageCodecPreload> image_module;
  TextureLoads textures;  // they decode while the meshes load and the acceleration structure builds
  try {
    if (cluster.root()) check_output_files(o);  // only rank 0 writes
    variant = with_context("--cache:", [&] { return parse_cache_variant(o.cache); });
    if (is_gltf_file(o.scene)) {
      desc = gltf_scene_desc(o.scene, o.camera);
    } else {
      if (!o.camera.empty()) fail("--camera " + o.camera + ": names a camera of a glTF file; " + o.scene + " is a scene file");
      desc = load_scene_desc(o.scene, AssetPaths(o.assets));
    }
    apply_overrides(o, desc);
    check_combinations(o, desc, variant);
    // An output image of a format the built-in writers do not take (.hdr) needs the image
    // module: load it while the meshes load (not before: a refused scene file or option costs no
    // module load). Only rank 0 writes images. Textures start its load themselves, the first
    // one of a format that the built-in reader does not take (scene/texture_loads.h); a render
    // of .exr or .png with JPEG textures or none never loads it.
    if (cluster.root() && !writes_without_module(o.output)) image_module.emplace();
    scene = load_scene(desc, textures);
  } catch (...) {
    setup_error = std::current_exception();
  }
  settle(cluster, setup_error);
  const bool reports = cluster.root() && !o.quiet;
  RenderStats stats;
  stats.load_s = seconds_since(t0);  // the scene file and meshes; the wait for textures after the set-up below is added to it

  std::optional<Renderer> renderer_slot;
  const uint64_t fingerprint = scene_fingerprint(scene);
  try {
    renderer_slot.emplace(scene, desc, render_options(o, variant, cluster));  // runs its frames in an arena of thread_count()
    textures.finish(scene);
    if (!o.cache_in.empty()) {
      const uint64_t loaded =
          with_context("--cache-in", [&] { return load_cache(o.cache_in, *renderer_slot->cache(), fingerprint); });
      if (reports) std::cerr << "icrender: loaded " << loaded << " records from " << o.cache_in << "\n";
    }
  } catch (...) {
    setup_error = std::current_exception();
  }
  settle(cluster, setup_error);
  stats.load_s += scene.report.times.textures_wait_s;
  stats.load = scene.report.times;
  if (reports) print_load_notes(scene);
  if (cluster.root())
    for (const auto& w : scene.report.warnings) warn(o, stats, w);
  Renderer& renderer = *renderer_slot;
  if (cluster.root() && renderer.lights().empty()) warn(o, stats, "the scene has no light; the image will be black");

  // The render starts while the image module still loads (part of a core in the dynamic
  // loader): a user waits less that way, though render_s then holds the load's share of the
  // cores. ICRENDER_RENDER_ALONE=1 waits for the module first, so that render_s and
  // render_cpu_s are the render's alone: the perf/ scripts that compare render times set it.
  // Ranks of a distributed render always wait: ranks that share a machine share its cores.
  if (image_module && (render_alone() || cluster.size() > 1)) {
    const auto t_wait = Clock::now();
    image_module->finish();
    stats.module_wait_s = seconds_since(t_wait);
    stats.render_alone = true;
  }
  RayLog ray_log;
  if (!o.record_rays.empty()) renderer.set_ray_log(&ray_log);
  FramesOutput out;
  RemoveImagesUnlessDone cleanup{&out.written};
  render_frames(o, desc, renderer, stats, out);
  stats.ranks = gather_rank_stats(cluster, stats);
  if (!cluster.root()) return 0;  // rank 0 writes everything
  if (!o.record_rays.empty()) with_context("--record-rays", [&] { ray_log.write(o.record_rays); });
  if (!o.cache_out.empty()) with_context("--cache-out", [&] { save_cache(o.cache_out, renderer.cache()->global(), fingerprint); });
  if (!o.video.empty()) encode_video(o, out.written);
  if (!o.stats.empty()) write_run_stats(o, stats, out);
  cleanup.done = true;
  if (!o.quiet)
    std::cerr << "icrender: wrote " << (o.frames > 1 ? std::to_string(o.frames) + " frames to " : "")
              << out.written.back().string() << " (" << out.last.width << "x" << out.last.height << ", "
              << stats.render_s << " s render, " << records_computed(stats) << " records"
              << (cluster.size() > 1 ? " over " + std::to_string(cluster.size()) + " ranks" : "") << ")\n";
  return 0;
}

}  // namespace icr::cli
