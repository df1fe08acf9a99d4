/*
 * test_perf_lockstep.cpp: the lockstep benchmark (perf/lockstep.cpp) renders what icrender
 * renders. perf/animation's FPS comparisons and perf/table1's and perf/speedup's speed-ups rest
 * on it, so a lockstep render that drifted from the CLI's (another camera path, a cache that does
 * not live on between frames or does between stills, a variant mixed up with another) would make
 * them meaningless.
 *
 * At one thread every variant is deterministic and computes the same records as icrender's WF
 * (LW's own thread sees its local records; LCK's lock is uncontended), so per frame (orbits) and
 * per round (stills, each from an empty cache) the records created and the lookups must equal
 * the CLI's exactly; so must a configuration's second copy (an A/A run, "wf-2", "wf-1-2"). Bad
 * options get one error line.
 */
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support.h"

namespace icr::test {
namespace {

const std::string kScene = (source_dir() / "perf" / "scenes" / "cornell-orbit.json").string();
const std::string kArgs = " --width 48 --height 32 --frames 3 --threads 1";
// What icrender-lockstep renders: the same samples in every pixel, 9 where the scene says nothing
// (the orbit scenes say 1), and Ward's record radius and rule alone (the paper's: no neighbour
// clamping, 1.5 pixels' smallest spacing).
const std::string kFixedSampling = " --noise-threshold 0 --error-metric ward --no-neighbour-clamp --min-spacing 1.5";
const std::string kPaperSampling = " --spp 9" + kFixedSampling;

CliResult run_lockstep(const std::string& args) { return run_program(ICRENDER_LOCKSTEP_BIN, args); }

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(Lockstep, EveryVariantRendersTheCliFramesAtOneThread) {
  TempDir dir;
  const auto stats = dir.path() / "cli.json";
  const CliResult cli = run_cli("render " + kScene + " -o " + (dir.path() / "f.exr").string() + kArgs +
                                kFixedSampling + " --cache wf --quiet --stats " + stats.string());
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  const auto out = dir.path() / "lockstep.json";
  const CliResult lock = run_lockstep(kScene + kArgs + " --variants lck,lw,wf,wf --json " + out.string());
  ASSERT_EQ(lock.exit_code, 0) << lock.output;

  const nlohmann::json expected = read_json(stats)["frames"];
  const nlohmann::json got = read_json(out);
  ASSERT_EQ(expected.size(), 3u);
  for (const char* v : {"lck", "lw", "wf", "wf-2"}) {
    SCOPED_TRACE(v);
    const nlohmann::json& variant = got["variants"][v];
    ASSERT_EQ(variant["frames"].size(), expected.size());
    uint64_t records = 0;
    for (size_t f = 0; f < expected.size(); ++f) {
      EXPECT_EQ(variant["frames"][f]["records_created"], expected[f]["records_created"]) << "frame " << f + 1;
      EXPECT_EQ(variant["frames"][f]["lookups"], expected[f]["lookups"]) << "frame " << f + 1;
      records += variant["frames"][f]["records_created"].get<uint64_t>();
    }
    EXPECT_GT(records, 0u);
    EXPECT_EQ(variant["records_created"].get<uint64_t>(), records);
    EXPECT_EQ(variant["records"].get<uint64_t>(), records);  // after the last merge, LW too
    EXPECT_EQ(variant["records_lost"].get<uint64_t>(), 0u);
  }
}

// Stills: every configuration at 1 thread, two rounds, against one CLI still of the same size.
TEST(Lockstep, EveryStillRendersTheCliStillAtOneThread) {
  const std::string scene = (source_dir() / "scenes" / "cornell.json").string();
  const std::string size = " --width 24 --height 16";
  TempDir dir;
  const auto stats = dir.path() / "cli.json";
  const CliResult cli = run_cli("render " + scene + " -o " + (dir.path() / "s.exr").string() + size +
                                kPaperSampling + " --threads 1 --cache wf --free --quiet --stats " + stats.string());  // lockstep renders free
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  const auto out = dir.path() / "stills.json";
  const CliResult lock =
      run_lockstep(scene + size + " --stills --rounds 2 --configs tra-1,lck-1,lw-1,wf-1,wf-1 --json " + out.string());
  ASSERT_EQ(lock.exit_code, 0) << lock.output;

  const nlohmann::json expected = read_json(stats);
  const nlohmann::json got = read_json(out);
  ASSERT_GT(expected["records"].get<uint64_t>(), 0u);
  ASSERT_EQ(got["orders"].size(), 2u);
  EXPECT_EQ(got["orders"][0][0], "tra-1");  // rotating: round 2 starts with the second
  EXPECT_EQ(got["orders"][1][0], "lck-1");
  for (const char* c : {"tra-1", "lck-1", "lw-1", "wf-1", "wf-1-2"}) {
    SCOPED_TRACE(c);
    const nlohmann::json& rounds = got["configs"][c];
    ASSERT_EQ(rounds.size(), 2u);
    for (const nlohmann::json& s : rounds) {
      SCOPED_TRACE("round " + std::to_string(s["round"].get<int>()));
      EXPECT_EQ(s["variant"], std::string(c).substr(0, std::string(c).find('-')));
      EXPECT_EQ(s["threads"], 1);
      EXPECT_EQ(s["cache"]["records_created"], expected["cache"]["records_created"]);
      EXPECT_EQ(s["records"], expected["records"]);  // an empty cache each round
      EXPECT_EQ(s["lookups"], expected["lookups"]);
      EXPECT_EQ(s["rays"]["total"], expected["rays"]["total"]);
      EXPECT_EQ(s["records_lost"], 0);
      EXPECT_GT(s["render_s"].get<double>(), 0.0);
    }
  }
}

TEST(Lockstep, BadOptionsGetOneErrorLine) {
  TempDir dir;
  const std::string json = " --json " + (dir.path() / "out.json").string();
  for (const std::string& args : {kScene + kArgs + " --variants wf,xx" + json, kScene + kArgs + " --variants wf,," + json,
                                  kScene + " --threads 2 --variants tra" + json,
                                  kScene + " --stills --configs tra-2" + json, kScene + " --stills --configs wf-0" + json,
                                  kScene + " --stills --configs wf" + json, kScene + " --stills --configs xx-1" + json,
                                  kScene + " --stills --configs wf-2x" + json, kScene + " --stills" + json,
                                  kScene + " --stills --configs wf-1 --frames 3" + json, kScene + " --rounds 2" + json,
                                  (dir.path() / "missing.json").string() + json}) {
    SCOPED_TRACE(args);
    const CliResult r = run_lockstep(args);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(r.output.rfind("icrender-lockstep: error: ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.json"));
  }
}

}  // namespace
}  // namespace icr::test
