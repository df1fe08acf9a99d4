/*
 * cli.cpp: see cli.h.
 */
#include "cli/cli.h"

#include <cstdio>
#include <cstring>
#include <new>

#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <tbb/version.h>

#include "cache/octree.h"
#include "cli/render_command.h"
#include "cli/view_command.h"
#include "core/error.h"
#include "core/module.h"
#include "render/cluster.h"

namespace icr::cli {
namespace {

// The folders searched for the image and MPI modules, in order ("A, B").
std::string module_folder_list() {
  std::string list;
  for (const auto& folder : module_folders()) list += (list.empty() ? "" : ", ") + folder.string();
  return list.empty() ? "(the executable's folder is unknown)" : list;
}

// The version, the libraries it was built on, and where it looks for its modules.
std::string version_line() {
  return std::string("icrender ") + ICRENDER_VERSION + " (Embree " + std::to_string(RTC_VERSION_MAJOR) + "." +
         std::to_string(RTC_VERSION_MINOR) + "." + std::to_string(RTC_VERSION_PATCH) + ", oneTBB " +
         TBB_VERSION_STRING + ", OpenImageIO " + OIIO_VERSION_STRING + ")\nmodules: " + module_folder_list();
}

// One line per parse error. CLI11's own "simple" message adds a "Run with --help" line.
std::string parse_failure_line(const CLI::App*, const CLI::Error& e) {
  std::string what = e.what();
  for (const char* prefix : {"The following arguments were not expected: ", "The following argument was not expected: "})
    if (what.rfind(prefix, 0) == 0) what = "unknown option or argument: " + what.substr(std::strlen(prefix)) + " (see --help)";
  return "icrender: error: " + one_line(what) + "\n";
}

int report_error(const char* what) {
  std::fprintf(stderr, "icrender: error: %s\n", one_line(what).c_str());
  return 1;
}

// `icrender view`: one process, no ranks; every failure before it listens is one error line.
int run_view_reporting_errors(const ViewOptions& o) {
  try {
    return run_view(o);
  } catch (const InputError& e) {
    return report_error(e.what());
  } catch (const CacheFull& e) {
    return report_error(("--cache-mb " + std::to_string(o.render.cache_mb) + ": " + e.what() + "; raise --cache-mb").c_str());
  } catch (const std::bad_alloc&) {
    return report_error("out of memory");
  } catch (const std::exception& e) {
    return report_error(e.what());
  }
}

// Runs the render on this process's rank, turning every exception into one error line and exit
// status 1. Past the ranks' agreement that the setup succeeded (render_command.cpp's settle), a
// failure on one rank of several ends all of them at once: the others would wait for it forever.
int run_reporting_errors(const Options& o) {
  std::unique_ptr<Cluster> cluster;
  const auto fail_all = [&](int status) {
    if (cluster && cluster->size() > 1) cluster->abort(status);
    return status;
  };
  try {
    cluster = join_cluster();
    return run_render(o, *cluster);
  } catch (const QuietFailure&) {
    return 1;
  } catch (const AgreedFailure& e) {
    return report_error(e.what());
  } catch (const InputError& e) {
    return fail_all(report_error(e.what()));
  } catch (const CacheFull& e) {
    return fail_all(report_error(("--cache-mb " + std::to_string(o.cache_mb) + ": " + e.what() + "; raise --cache-mb").c_str()));
  } catch (const std::bad_alloc&) {
    return fail_all(report_error("out of memory"));
  } catch (const std::exception& e) {
    return fail_all(report_error(e.what()));
  } catch (...) {
    return fail_all(report_error("unexpected failure"));
  }
}

}  // namespace

int run_command_line(int argc, char** argv) {
  if (argc >= 2 && argv[1][0] != '-' && std::strcmp(argv[1], "render") != 0 && std::strcmp(argv[1], "view") != 0) {
    std::fprintf(stderr, "icrender: error: unknown command '%s' (expected: render or view; see --help)\n", one_line(argv[1]).c_str());
    return 2;
  }
  CLI::App app{"icrender: global illumination through a shared irradiance cache"};
  app.set_version_flag("--version", version_line());
  app.require_subcommand(1);
  app.failure_message(parse_failure_line);
  Options o;
  add_render_options(*app.add_subcommand("render", "render a scene file to an image"), o);
  ViewOptions view;
  CLI::App* view_command = app.add_subcommand("view", "look around a scene in the browser while it renders");
  add_view_options(*view_command, view);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // 0 for --help and --version
  }
  if (view_command->parsed()) return run_view_reporting_errors(view);
  return run_reporting_errors(o);
}

}  // namespace icr::cli
