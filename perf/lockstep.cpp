/*
 * lockstep.cpp: icrender-lockstep, the animation benchmark that times cache variants side by
 * side, frame by frame, in one process.
 *
 *   icrender-lockstep SCENE.json --variants lck,lw,wf --threads N --frames F [--orbit]
 *                     [--width W --height H] [--spp N] [--assets DIR]... --json OUT.json
 *
 * One Renderer per variant (each with its own Embree scene, lights and cache) over one loaded
 * scene. Frame f is rendered by every variant before frame f + 1 by any, in an order that
 * rotates with f (A B C, B C A, ...), so the variants' frame-f times are taken within a second
 * of each other: a shared host whose speed drifts by tens of percent over minutes slows the
 * variants of one frame alike, and the sum over frames compares variants to about a percent,
 * where separate processes minutes apart compare them to several. The renders are exactly
 * icrender's (Renderer::render_frame, the same camera path); no image is written. A variant
 * listed twice (--variants wf,wf) runs twice, the second as "wf-2": an A/A check of the protocol.
 *
 * OUT.json: {"variants": {"wf": {"frames": [{"frame", "time_s", "records_created", "lookups",
 * "interpolated_share"}...], "records", "records_lost", "records_created",
 * "render_s", "render_cpu_s", "mean_fps_2_to_f"}, ...}, "threads", "frames", "order"}.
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
  std::string scene, json, variants = "lck,lw,wf";
  std::vector<std::string> assets;
  int threads = 2, frames = 100;
  std::optional<int> width, height, spp;
  bool orbit = false;
};

// A variant listed again runs again under "name-2", "name-3": an A/A run (wf,wf) shows how
// closely the protocol compares two identical configurations.
std::vector<CacheVariant> parse_variants(const std::string& list, std::vector<std::string>& labels) {
  std::vector<CacheVariant> out;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    const CacheVariant v = with_context("--variants:", [&] { return parse_cache_variant(name); });
    const auto repeats = std::count(out.begin(), out.end(), v);
    out.push_back(v);
    labels.push_back(repeats ? name + "-" + std::to_string(repeats + 1) : name);
  }
  if (out.empty()) fail("--variants: no variant given");
  return out;
}

int run(const Options& o) {
  with_context("--json", [&] { check_writable_file(o.json); });
  std::vector<std::string> labels;
  const std::vector<CacheVariant> variants = parse_variants(o.variants, labels);
  for (CacheVariant v : variants)
    if (v == CacheVariant::tra && o.threads > 1) fail("--variants: tra is single-threaded; use --threads 1");
  SceneDesc desc = load_scene_desc(o.scene, AssetPaths(o.assets));
  if (o.width) desc.camera.width = *o.width;
  if (o.height) desc.camera.height = *o.height;
  if (o.spp) desc.render.spp = *o.spp;
  validate_camera(desc.camera, "camera");
  if (desc.render.gi != GiMode::ic) fail(o.scene + ": render.gi must be ic: the benchmark compares caches");
  const Scene scene = load_scene(desc);

  std::vector<std::unique_ptr<Renderer>> renderers;
  std::vector<RenderStats> totals(variants.size());
  std::vector<nlohmann::json> frames(variants.size(), nlohmann::json::array());
  for (CacheVariant v : variants) {
    RenderOptions options;
    options.threads = o.threads;
    options.cache = v;
    renderers.push_back(std::make_unique<Renderer>(scene, desc, options));
  }
  const bool moving = o.orbit || !desc.camera_path.empty();
  nlohmann::json order = nlohmann::json::array();
  for (int f = 0; f < o.frames; ++f) {
    const CameraDesc camera = camera_for_frame(desc, f, o.frames, o.orbit);
    for (size_t k = 0; k < variants.size(); ++k) {
      const size_t i = (size_t(f) + k) % variants.size();  // rotating: no variant always goes first
      if (moving) renderers[i]->set_camera(camera);
      RenderStats frame;
      renderers[i]->render_frame(frame);
      add_frame(totals[i], frame);
      frames[i].push_back(frame_to_json(f, frame));  // as icrender's --stats frames
      if (f == 0) order.push_back(labels[i]);
    }
  }

  nlohmann::json out = {{"scene", o.scene}, {"threads", o.threads}, {"frames", o.frames}, {"first_frame_order", order}};
  for (size_t i = 0; i < variants.size(); ++i) {
    double later = 0;
    for (size_t f = 1; f < frames[i].size(); ++f) later += frames[i][f]["time_s"].get<double>();
    const RenderStats& s = totals[i];
    out["variants"][labels[i]] = {
        {"frames", frames[i]},
        {"records", s.cache.records},
        {"records_lost", s.cache.records_lost},
        {"records_created", s.totals.records_created},
        {"render_s", s.render_s},
        {"render_cpu_s", s.render_cpu_s},
        {"mean_fps_2_to_f", later > 0 ? double(o.frames - 1) / later : 0.0}};
  }
  write_stats(o.json, out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icrender-lockstep: cache variants timed side by side, frame by frame"};
  Options o;
  app.add_option("scene", o.scene, "scene file (JSON)")->required();
  app.add_option("--json", o.json, "per-variant, per-frame statistics (JSON)")->required();
  app.add_option("--variants", o.variants, "comma-separated cache variants (default lck,lw,wf)");
  app.add_option("--threads", o.threads, "TBB threads per render")->check(CLI::Range(1, 4096));
  app.add_option("--frames", o.frames, "frames; every variant's cache lives on between them")->check(CLI::Range(1, 100000));
  app.add_flag("--orbit", o.orbit, "a 360-degree orbit of the eye around the look-at point");
  app.add_option("--width", o.width, "image width in pixels")->check(CLI::Range(1, 16384));
  app.add_option("--height", o.height, "image height in pixels")->check(CLI::Range(1, 16384));
  app.add_option("--spp", o.spp, "camera samples per pixel")->check(CLI::Range(1, 65536));
  app.add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  return icr::perf::tool_main(app, "icrender-lockstep", argc, argv, [&] { return run(o); });
}
