/*
 * options.h: the icrender command line, parsed once into a plain struct (CLI11), and the
 * overrides it makes to a scene file's settings. Every number is range-checked at parse
 * time with a message that says what is wrong ("'abc' is not an integer").
 */
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/defaults.h"
#include "scene/scene_desc.h"

namespace icr::cli {

// What the command line gave for one option of a render setting (scene/render_settings.h):
// the member that its kind binds.
struct SettingInput {
  std::optional<long long> integer;
  std::optional<unsigned long long> unsigned_integer;
  std::optional<float> real;
  std::string choice;
  bool flag = false;
  bool given() const { return integer || unsigned_integer || real || !choice.empty() || flag; }
};

struct Options {
  std::string scene, output, stats, cache = "wf";
  std::string camera;  // --camera: a glTF file's camera by name
  std::vector<std::string> assets;
  std::optional<int> threads;  // unset: every core (render_command.cpp, thread_count)
  std::optional<int> width, height;
  bool quiet = false;
  bool deterministic = false, free = false;  // neither: the default (render_command.cpp)
  int tile = kDefaultTile;
  int cache_mb = kDefaultCacheMiB;
  std::map<std::string, SettingInput> settings;  // by option flag ("--spp")
  int frames = 1;
  bool orbit = false;
  std::string video, cache_in, cache_out, record_rays;
};

// The "render" subcommand's options, bound to `o`.
void add_render_options(CLI::App& render, Options& o);

// Applies the command line to the scene file's settings and validates the result.
void apply_overrides(const Options& o, SceneDesc& desc);

// A number as a user would write it: 200, 0.25, 1e+06.
std::string short_number(double v);

}  // namespace icr::cli
