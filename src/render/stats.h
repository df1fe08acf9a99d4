/*
 * stats.h: what --stats FILE.json reports: time per phase, rays by kind, scene size, cache
 * counters and the cache variant's overhead.
 */
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cache/cache.h"
#include "tasks/thread_stats.h"
#include "scene/render_settings.h"
#include "render/cluster.h"
#include "scene/scene.h"

namespace icr {

struct RenderStats {
  double load_s = 0, accel_s = 0, overture_s = 0, render_s = 0, write_s = 0;
  LoadTimes load;              // load_s by phase (scene/scene.h)
  double module_wait_s = 0;    // waiting for the image module's load before the render
  bool render_alone = false;   // the render began after the module's load (render_command.cpp)
  double render_cpu_s = 0;     // process CPU seconds during render_s: render_cpu_s / render_s = cores kept busy
  ThreadStats totals;          // summed over threads
  CacheStats cache;
  bool has_cache = false;
  std::string variant;
  int threads = 1;
  bool deterministic = false;  // rendered by deterministic passes (or without a cache)
  size_t triangles = 0, materials = 0, lights = 0, emitter_triangles = 0, degenerate_skipped = 0;
  int width = 0, height = 0;
  int frames = 0;              // frames these statistics cover: 1 for a frame's, summed by add_frame
  RenderSettings settings;     // the frame's settings: those with a stats key are reported
  std::vector<std::string> warnings;  // the run's warnings as printed, without "icrender: warning: "
  std::vector<ExchangeStats> ranks;   // per rank, when several ranks shared the render (at rank 0)
};

// Folds one frame into a run's statistics: times and counters add up; the scene, the cache's
// state and the variant are the latest frame's; the warnings are the run's.
void add_frame(RenderStats& run, const RenderStats& frame);

// Records computed by the whole render: this process's, or every rank's where ranks shared it.
uint64_t records_computed(const RenderStats& stats);

nlohmann::json stats_to_json(const RenderStats& stats);
// One entry of --stats "frames" for frame index `frame` (0-based; written 1-based).
nlohmann::json frame_to_json(int frame, const RenderStats& stats);
// Writes the statistics as indented JSON, atomically (core/atomic_file.h).
void write_stats(const std::filesystem::path& path, const nlohmann::json& stats);

}  // namespace icr
