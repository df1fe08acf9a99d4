/*
 * lockstep.cpp: icrender-lockstep, the benchmark that times cache configurations side by side in
 * one process: an animation frame by frame (perf/animation), or still images round by round
 * (--stills: perf/table1, perf/speedup).
 *
 *   icrender-lockstep SCENE.json --variants lck,lw,wf --threads N --frames F [--orbit]
 *                     [--width W --height H] [--spp N] [--walk-lookups] [--assets DIR]... --json OUT.json
 *   icrender-lockstep SCENE.json --stills --configs tra-1,lck-1,...,wf-8 --rounds R
 *                     [--width W --height H] [--spp N] [--assets DIR]... --json OUT.json
 *
 * The scene is loaded once. Orbits: one Renderer per variant (each with its own Embree scene,
 * lights and cache); frame f is rendered by every variant before frame f + 1 by any, in an
 * order that rotates with f (A B C, B C A, ...). Stills: R rounds; in round r every
 * configuration (VARIANT-THREADS) renders the still once from an empty cache (a Renderer of its
 * own, as one icrender process), starting with configuration r mod n. Either way the times
 * compared are taken seconds apart: a shared host whose speed drifts by tens of percent over
 * minutes slows them alike, where separate processes minutes apart compare them to several
 * percent. The renders are exactly icrender's (Renderer::render_frame, the same camera) under
 * the paper's protocol: the same samples in every pixel (9 where neither --spp nor the scene
 * says) and Ward's record radius at the scene's accuracy (0.25 where it says none); no image is
 * written. A variant or configuration listed again runs again as "NAME-2", "NAME-3"
 * (wf,wf; wf-2,wf-2 gives "wf-2" and "wf-2-2"): an A/A check of the protocol. Stills print a
 * line per render to stderr (round, configuration, render seconds).
 *
 * OUT.json, orbits: {"variants": {"wf": {"frames": [{"frame", "time_s", "records_created",
 * "lookups", "interpolated_share"}...], "records", "records_lost", "records_created",
 * "render_s", "render_cpu_s", "mean_fps_2_to_f"}, ...}, "threads", "frames", "first_frame_order"}.
 * Stills: {"configs": {"wf-2": [icrender's --stats JSON of each round's render, plus "round"
 * and "position" (1-based place in its round)], ...}, "rounds", "orders": [[labels] per round]}.
 */
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "render/animation.h"
#include "render/renderer.h"
#include "render/stats.h"
#include "scene/assets.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "tool_main.h"

namespace {
using namespace icr;

struct Options {
  std::string scene, json, variants = "lck,lw,wf", configs;
  std::vector<std::string> assets;
  int threads = 2, frames = 100, rounds = 3;
  std::optional<int> width, height, spp;
  bool orbit = false, stills = false, walk_lookups = false;
};

// What one renderer of the benchmark is: a cache variant at a thread count, and its label.
struct Config {
  CacheVariant variant;
  int threads;
  std::string label;
};

std::vector<std::string> split_list(const std::string& option, const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) names.push_back(name);
  if (names.empty()) fail(option + ": nothing given");
  return names;
}

// A name listed again gets "-2", "-3": an A/A run (wf,wf) shows how closely the protocol
// compares two identical configurations.
std::string label_repeat(const std::string& name, std::vector<std::string>& seen) {
  const auto repeats = std::count(seen.begin(), seen.end(), name);
  seen.push_back(name);
  return repeats ? name + "-" + std::to_string(repeats + 1) : name;
}

void check_threads(CacheVariant v, int threads, const std::string& option) {
  if (v == CacheVariant::tra && threads > 1) fail(option + ": tra is single-threaded; use 1 thread");
}

// --variants lck,lw,wf at --threads N (the orbits).
std::vector<Config> parse_variants(const std::string& list, int threads) {
  std::vector<Config> out;
  std::vector<std::string> seen;
  for (const std::string& name : split_list("--variants", list)) {
    const CacheVariant v = with_context("--variants:", [&] { return parse_cache_variant(name); });
    check_threads(v, threads, "--variants");
    out.push_back({v, threads, label_repeat(name, seen)});
  }
  return out;
}

// --configs tra-1,wf-2,... (the stills): VARIANT-THREADS each.
std::vector<Config> parse_configs(const std::string& list) {
  std::vector<Config> out;
  std::vector<std::string> seen;
  for (const std::string& name : split_list("--configs", list)) {
    const auto dash = name.rfind('-');
    int threads = 0;
    if (dash != std::string::npos) {
      std::istringstream digits(name.substr(dash + 1));
      digits >> threads;
      if (!digits.eof() || digits.fail()) threads = 0;
    }
    if (threads < 1 || threads > 4096) fail("--configs: " + name + ": not VARIANT-THREADS (e.g. wf-2; threads 1 to 4096)");
    const CacheVariant v = with_context("--configs:", [&] { return parse_cache_variant(name.substr(0, dash)); });
    check_threads(v, threads, "--configs: " + name);
    out.push_back({v, threads, label_repeat(name, seen)});
  }
  return out;
}

RenderOptions render_options(const Config& c) {
  RenderOptions options;
  options.threads = c.threads;
  options.cache = c.variant;
  return options;
}

constexpr int kPaperSpp = 9;

// The scene file with the command line's size and samples; refuses a scene without the cache.
SceneDesc load_desc(const Options& o) {
  SceneDesc desc = load_scene_desc(o.scene, AssetPaths(o.assets));
  if (o.width) desc.camera.width = *o.width;
  if (o.height) desc.camera.height = *o.height;
  // The paper's protocol: every pixel takes the same camera samples (no adaptive sampling): 9
  // where neither --spp nor the scene file says, as the committed Table 1 and orbits were measured.
  desc.render.noise_threshold = 0;
  // And Ward's record radius, whatever the scene file says (its accuracy, or Ward's default).
  desc.render.error_metric = ErrorMetric::ward;
  // Ward's rule alone, as Table 1 and the orbits were measured: no neighbour clamping, and the
  // 1.5-pixel smallest spacing that was the default then (unless the scene file sets one).
  desc.render.neighbour_clamp = false;
  if (desc.render.min_spacing_px == RenderSettings{}.min_spacing_px) desc.render.min_spacing_px = 1.5f;
  if (o.spp) desc.render.spp = *o.spp;
  else if (desc.render.spp == RenderSettings{}.spp) desc.render.spp = kPaperSpp;
  if (o.walk_lookups) desc.render.lookups = LookupMode::walk;
  validate_camera(desc.camera, "camera");
  if (desc.render.gi != GiMode::ic) fail(o.scene + ": render.gi must be ic: the benchmark compares caches");
  return desc;
}

nlohmann::json run_orbits(const Options& o, const std::vector<Config>& configs, const SceneDesc& desc, const Scene& scene) {
  std::vector<std::unique_ptr<Renderer>> renderers;
  std::vector<RenderStats> totals(configs.size());
  std::vector<nlohmann::json> frames(configs.size(), nlohmann::json::array());
  for (const Config& c : configs) renderers.push_back(std::make_unique<Renderer>(scene, desc, render_options(c)));
  const bool moving = o.orbit || !desc.camera_path.empty();
  nlohmann::json order = nlohmann::json::array();
  for (int f = 0; f < o.frames; ++f) {
    const CameraDesc camera = camera_for_frame(desc, f, o.frames, o.orbit);
    for (size_t k = 0; k < configs.size(); ++k) {
      const size_t i = (size_t(f) + k) % configs.size();  // rotating: no variant always goes first
      if (moving) renderers[i]->set_camera(camera);
      RenderStats frame;
      renderers[i]->render_frame(frame);
      add_frame(totals[i], frame);
      frames[i].push_back(frame_to_json(f, frame));  // as icrender's --stats frames
      if (f == 0) order.push_back(configs[i].label);
    }
  }

  nlohmann::json out = {{"scene", o.scene}, {"threads", o.threads}, {"frames", o.frames}, {"first_frame_order", order}};
  for (size_t i = 0; i < configs.size(); ++i) {
    double later = 0;
    for (size_t f = 1; f < frames[i].size(); ++f) later += frames[i][f]["time_s"].get<double>();
    const RenderStats& s = totals[i];
    out["variants"][configs[i].label] = {
        {"frames", frames[i]},
        {"records", s.cache.records},
        {"records_lost", s.cache.records_lost},
        {"records_created", s.totals.records_created},
        {"render_s", s.render_s},
        {"render_cpu_s", s.render_cpu_s},
        {"mean_fps_2_to_f", later > 0 ? double(o.frames - 1) / later : 0.0}};
  }
  return out;
}

// One still of configuration c from an empty cache, as one icrender process renders it: its
// own Renderer (Embree scene, lights, cache), built outside the timed render.
nlohmann::json render_still(const Config& c, const SceneDesc& desc, const Scene& scene) {
  Renderer renderer(scene, desc, render_options(c));
  RenderStats stats;
  renderer.render_frame(stats);
  return stats_to_json(stats);
}

nlohmann::json run_stills(const Options& o, const std::vector<Config>& configs, const SceneDesc& desc, const Scene& scene) {
  nlohmann::json out = {{"scene", o.scene}, {"rounds", o.rounds}, {"orders", nlohmann::json::array()}};
  for (const Config& c : configs) out["configs"][c.label] = nlohmann::json::array();
  for (int r = 0; r < o.rounds; ++r) {
    nlohmann::json order = nlohmann::json::array();
    for (size_t k = 0; k < configs.size(); ++k) {
      const Config& c = configs[(size_t(r) + k) % configs.size()];  // rotating: no configuration always goes first
      nlohmann::json stats = render_still(c, desc, scene);
      std::fprintf(stderr, "icrender-lockstep: round %d/%d %s: %.3f s\n", r + 1, o.rounds, c.label.c_str(),
                   stats["render_s"].get<double>());  // a full table takes tens of minutes
      stats["round"] = r + 1;
      stats["position"] = k + 1;
      out["configs"][c.label].push_back(std::move(stats));
      order.push_back(c.label);
    }
    out["orders"].push_back(std::move(order));
  }
  return out;
}

int run(const Options& o) {
  with_context("--json", [&] { check_writable_file(o.json); });
  const std::vector<Config> configs = o.stills ? parse_configs(o.configs) : parse_variants(o.variants, o.threads);
  const SceneDesc desc = load_desc(o);
  const Scene scene = load_scene(desc);
  write_stats(o.json, o.stills ? run_stills(o, configs, desc, scene) : run_orbits(o, configs, desc, scene));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icrender-lockstep: cache variants timed side by side, frame by frame or round by round"};
  Options o;
  app.add_option("scene", o.scene, "scene file (JSON)")->required();
  app.add_option("--json", o.json, "per-variant, per-frame (or per-round) statistics (JSON)")->required();
  auto* stills = app.add_flag("--stills", o.stills, "still images in rounds (--configs, --rounds) instead of an animation");
  auto* variants = app.add_option("--variants", o.variants, "comma-separated cache variants (default lck,lw,wf)");
  auto* threads = app.add_option("--threads", o.threads, "TBB threads per render")->check(CLI::Range(1, 4096));
  auto* frames = app.add_option("--frames", o.frames, "frames; every variant's cache lives on between them")->check(CLI::Range(1, 100000));
  auto* orbit = app.add_flag("--orbit", o.orbit, "a 360-degree orbit of the eye around the look-at point");
  auto* configs = app.add_option("--configs", o.configs, "--stills: comma-separated VARIANT-THREADS, e.g. tra-1,wf-2");
  configs->needs(stills);
  stills->needs(configs);
  app.add_option("--rounds", o.rounds, "--stills: rounds; each configuration renders once a round")
      ->check(CLI::Range(1, 10000))->needs(stills);
  for (auto* animation_only : {variants, threads, frames, orbit}) stills->excludes(animation_only);
  app.add_option("--width", o.width, "image width in pixels")->check(CLI::Range(1, 16384));
  app.add_option("--height", o.height, "image height in pixels")->check(CLI::Range(1, 16384));
  app.add_option("--spp", o.spp, "camera samples per pixel")->check(CLI::Range(1, 65536));
  app.add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  app.add_flag("--walk-lookups", o.walk_lookups, "every camera sample walks the octree, as icrender --walk-lookups");
  return icr::perf::tool_main(app, "icrender-lockstep", argc, argv, [&] { return run(o); });
}
