/*
 * stats.cpp: see stats.h.
 */
#include "render/stats.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"

namespace icr {

void add_frame(RenderStats& run, const RenderStats& frame) {
  RenderStats merged = frame;
  merged.load_s = run.load_s;
  merged.load = run.load;
  merged.module_wait_s = run.module_wait_s;
  merged.render_alone = run.render_alone;
  merged.write_s = run.write_s;
  merged.warnings = run.warnings;
  merged.render_s = run.render_s + frame.render_s;
  merged.render_cpu_s = run.render_cpu_s + frame.render_cpu_s;
  merged.overture_s = run.overture_s + frame.overture_s;
  merged.totals = run.totals;
  merged.totals += frame.totals;
  merged.frames = run.frames + frame.frames;
  run = merged;
}

namespace {

// The settings that have a stats key, at that key: a choice by its name, a whole number as one.
void write_settings(nlohmann::json& j, const RenderSettings& settings) {
  for (const SettingSpec& spec : render_setting_table()) {
    if (!spec.stats_key) continue;
    const double v = spec.stats_value(settings);
    nlohmann::json& at = j[nlohmann::json::json_pointer(spec.stats_key)];
    if (spec.kind == SettingKind::choice) at = spec.choices[size_t(v)];
    else if (spec.kind == SettingKind::integer || spec.kind == SettingKind::unsigned_integer) at = (long long)v;
    else at = v;
  }
}

}  // namespace

nlohmann::json frame_to_json(int frame, const RenderStats& s) {
  const ThreadStats& t = s.totals;
  const double pixels = double(s.width) * double(s.height);
  return {{"frame", frame + 1}, {"time_s", s.render_s}, {"records_created", t.records_created}, {"lookups", t.lookups},
          {"mean_spp", pixels > 0 ? double(t.camera_samples) / pixels : 0.0},
          {"interpolated_share", t.lookups ? double(t.interpolated) / double(t.lookups) : 0.0}};
}

nlohmann::json stats_to_json(const RenderStats& s) {
  using nlohmann::json;
  const auto& r = s.totals.rays.by_kind;
  const uint64_t total_rays = r[0] + r[1] + r[2] + r[3];
  json j;
  j["variant"] = s.variant;
  j["threads"] = s.threads;
  j["deterministic"] = s.deterministic;
  const double pixels = double(s.width) * double(s.height) * double(std::max(1, s.frames));
  j["image"] = {{"width", s.width}, {"height", s.height},
                {"mean_spp", pixels > 0 ? double(s.totals.camera_samples) / pixels : 0.0}};
  j["render_s"] = s.render_s;
  j["phases"] = {{"load_s", s.load_s}, {"load_meshes_s", s.load.meshes_s}, {"load_textures_s", s.load.textures_wait_s},
                 {"texture_decode_s", s.load.texture_decode_s}, {"accel_s", s.accel_s}, {"overture_s", s.overture_s},
                 {"render_s", s.render_s}, {"render_cpu_s", s.render_cpu_s}, {"write_s", s.write_s},
                 {"module_wait_s", s.module_wait_s}, {"render_alone", s.render_alone}};
  j["rays"] = {{"primary", r[int(RayKind::primary)]}, {"shadow", r[int(RayKind::shadow)]},
               {"hemisphere", r[int(RayKind::hemisphere)]}, {"path", r[int(RayKind::path)]}, {"total", total_rays}};
  j["scene"] = {{"triangles", s.triangles}, {"materials", s.materials}, {"lights", s.lights},
                {"emitter_triangles", s.emitter_triangles}, {"degenerate_skipped", s.degenerate_skipped}};
  j["warnings"] = s.warnings;
  j["lookups"] = s.totals.lookups;
  j["records"] = s.has_cache ? s.cache.records : 0;
  j["records_lost"] = s.has_cache ? s.cache.records_lost : 0;
  j["cache_bytes"] = s.has_cache ? s.cache.cache_bytes : 0;
  j["cache"] = {{"hemisphere_rays", r[int(RayKind::hemisphere)]},
                // The lookups' share of the render's CPU seconds (interpolate_s is itself CPU time).
                {"lookup_share_of_render_cpu", s.render_cpu_s > 0 ? s.totals.interpolate_seconds / s.render_cpu_s : 0.0}};
  // The settings and counters declared with a stats key (render_settings.h, thread_stats.h).
  write_settings(j, s.settings);
  s.totals.for_each_counter([&](const char* key, auto value) { j[nlohmann::json::json_pointer(key)] = value; });
  if (s.has_cache) {
    if (s.variant == "lck") j["lock_wait_s"] = s.cache.lock_wait_s;
    if (s.variant == "lw") {
      j["merge_s"] = s.cache.merge_s;
      j["records_per_thread"] = s.cache.records_per_thread;
    }
    if (s.variant == "wf") j["cas_races"] = s.cache.cas_races;
  }
  if (!s.ranks.empty()) {
    // A render shared among ranks: "cache" above is rank 0's; these are every rank's.
    json ranks = json::array();
    for (const ExchangeStats& r : s.ranks) {
      ranks.push_back({{"rank", r.rank}, {"tiles", r.tiles}, {"records_computed", r.records_computed},
                       {"records_received", r.records_received}, {"bytes_sent", r.bytes_sent}, {"mpi_s", r.mpi_s}});
    }
    j["ranks"] = ranks;
    j["records_computed_all_ranks"] = records_computed(s);
  }
  return j;
}

uint64_t records_computed(const RenderStats& stats) {
  if (stats.ranks.empty()) return stats.totals.records_created;
  uint64_t sum = 0;
  for (const ExchangeStats& r : stats.ranks) sum += r.records_computed;
  return sum;
}

void write_stats(const std::filesystem::path& path, const nlohmann::json& stats) {
  write_stream_atomically(path, [&](std::ostream& out) { out << stats.dump(2) << "\n"; });
}

}  // namespace icr
