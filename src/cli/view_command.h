/*
 * view_command.h: `icrender view SCENE [--port N] [--host ADDR] [--out-dir DIR] [render
 * options]`: loads the scene as `icrender render` does, prints
 * "icrender: viewing SCENE at http://HOST:PORT/" on stdout once it listens, and serves the
 * viewer (view/view_server.h) until SIGINT or SIGTERM, then returns 0.
 */
#pragma once
#include <string>

#include <CLI/CLI.hpp>

#include "cli/options.h"

namespace icr::cli {

struct ViewOptions {
  Options render;             // the render options, as `icrender render` reads them
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string out_dir;        // empty: the page has no save button
};

// The "view" subcommand's options, bound to `o`: the render options without the output files
// and the animation.
void add_view_options(CLI::App& view, ViewOptions& o);

// Throws InputError on failure (before it listens: nothing is left behind).
int run_view(const ViewOptions& o);

}  // namespace icr::cli
