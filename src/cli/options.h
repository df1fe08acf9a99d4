/*
 * options.h: the icrender command line, parsed once into a plain struct (CLI11), and the
 * overrides it makes to a scene file's settings. Every number is range-checked at parse
 * time with a message that says what is wrong ("'abc' is not an integer").
 */
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/defaults.h"
#include "scene/scene_desc.h"

namespace icr::cli {

struct Options {
  std::string scene, output, stats, gi, error_metric, lookups, cache = "wf";
  std::vector<std::string> assets;
  std::optional<int> threads;  // unset: every core (render_command.cpp, thread_count)
  std::optional<int> spp, width, height, bounces, rays_per_record, light_samples;
  std::optional<float> accuracy, min_spacing, max_spacing, noise_threshold;
  bool overture = false, no_overture = false, no_gradients = false, walk_lookups = false, quiet = false;
  bool deterministic = false, free = false;  // neither: the default (render_command.cpp)
  int tile = kDefaultTile;
  int cache_mb = kDefaultCacheMiB;
  std::optional<uint32_t> seed;
  int frames = 1;
  bool orbit = false;
  std::string video, cache_in, cache_out, record_rays;
};

// The "render" subcommand's options, bound to `o`.
void add_render_options(CLI::App& render, Options& o);

// "none", "ic" or "path"; throws InputError naming --gi otherwise.
GiMode parse_gi_mode(const std::string& name);

// Applies the command line to the scene file's settings and validates the result.
void apply_overrides(const Options& o, SceneDesc& desc);

// A number as a user would write it: 200, 0.25, 1e+06.
std::string short_number(double v);

}  // namespace icr::cli
