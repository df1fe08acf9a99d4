/*
 * tool_main.h: the main() of every perf/ tool, written once: parse the command line (CLI11),
 * run, and turn any failure into one line "TOOL: error: ..." and exit status 1, as icrender does.
 */
#pragma once
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"

namespace icr::perf {

// `app` has the tool's options bound; `run` is called once they are parsed.
inline int tool_main(CLI::App& app, const std::string& tool, int argc, char** argv, const std::function<int()>& run) {
  app.failure_message([tool](const CLI::App*, const CLI::Error& e) { return tool + ": error: " + one_line(e.what()) + "\n"; });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool.c_str(), one_line(e.what()).c_str());
  }
  return 1;
}

}  // namespace icr::perf
