/*
 * test_cli_defaults.cpp: what a render takes when the command line does not say (read back from
 * --stats, in-process): every core TBB may use without --threads, 1 for the single-threaded
 * traditional cache, the number given with it; and whether the render waited for the image
 * module (ICRENDER_RENDER_ALONE) or started while it loaded.
 */
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/info.h>

#include "cli_support.h"

namespace icr::test {
namespace {

// The --stats of a tiny Cornell render with `options`.
nlohmann::json render_stats(const std::string& options) {
  TempDir dir;
  const auto stats = dir.path() / "stats.json";
  const CliResult r = run_cli_in_process("render " + (source_dir() / "scenes" / "cornell.json").string() + " -o " +
                                         (dir.path() / "out.hdr").string() +
                                         " --width 16 --height 12 --spp 1 --rays-per-record 16 --quiet --stats " +
                                         stats.string() + " " + options);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(stats);
  return nlohmann::json::parse(in);
}

// Sets an environment variable for one scope (unset before and after).
struct ScopedEnv {
  ScopedEnv(const char* name, const char* value) : name(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name); }
  const char* name;
};

TEST(CliDefaults, ThreadsAreEveryCoreUnlessGivenAndOneForTheTraditionalCache) {
  unsetenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  EXPECT_EQ(render_stats("").at("threads").get<int>(), tbb::info::default_concurrency());
  EXPECT_EQ(render_stats("--cache tra").at("threads").get<int>(), 1);
  EXPECT_EQ(render_stats("--threads 3").at("threads").get<int>(), 3);
}

TEST(CliDefaults, RanksOnOneMachineShareItsCores) {
  const ScopedEnv ranks("OMPI_COMM_WORLD_LOCAL_SIZE", "2");
  EXPECT_EQ(render_stats("").at("threads").get<int>(), std::max(1, tbb::info::default_concurrency() / 2));
}

TEST(CliDefaults, TheRenderWaitsForTheImageModuleOnlyWhenAskedTo) {
  unsetenv("ICRENDER_RENDER_ALONE");
  EXPECT_FALSE(render_stats("").at("phases").at("render_alone").get<bool>());
  {
    const ScopedEnv alone("ICRENDER_RENDER_ALONE", "1");
    EXPECT_TRUE(render_stats("").at("phases").at("render_alone").get<bool>());
  }
  const ScopedEnv not_alone("ICRENDER_RENDER_ALONE", "0");
  EXPECT_FALSE(render_stats("").at("phases").at("render_alone").get<bool>());
}

}  // namespace
}  // namespace icr::test
