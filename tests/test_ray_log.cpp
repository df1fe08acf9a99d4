/*
 * test_ray_log.cpp: --record-rays logs exactly the rays a render casts. A small Cornell render
 * (in-process, one thread) writes its ray log and --stats; the log must hold as many rays of
 * each kind as --stats counted, every one with a finite origin, a unit direction and a
 * positive tfar, and an occlusion query exactly for the shadow rays. A log cut short is refused.
 */
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "accel/accel.h"
#include "accel/ray_log.h"
#include "cli_support.h"
#include "core/error.h"

namespace icr {
namespace {

TEST(RayLog, HoldsEveryRayTheRenderCastByKind) {
  test::TempDir dir;
  const auto d = dir.path().string();
  const auto result = test::run_cli_in_process("render " + (test::source_dir() / "scenes" / "cornell.json").string() +
                                               " -o " + d + "/out.exr --width 48 --height 32 --spp 1 --quiet" +
                                               " --record-rays " + d + "/rays.log --stats " + d + "/stats.json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream in(dir.path() / "stats.json");
  const auto stats = nlohmann::json::parse(in);
  const std::vector<LoggedRay> rays = RayLog::read(dir.path() / "rays.log");
  ASSERT_EQ(rays.size(), stats["rays"]["total"].get<size_t>());
  size_t by_kind[int(RayKind::count)] = {};
  for (const LoggedRay& r : rays) {
    ASSERT_LT(r.kind, int(RayKind::count));
    ++by_kind[r.kind];
    EXPECT_EQ(r.query == 1, r.kind == int(RayKind::shadow)) << "kind " << int(r.kind);
    const float len = std::sqrt(r.dir[0] * r.dir[0] + r.dir[1] * r.dir[1] + r.dir[2] * r.dir[2]);
    ASSERT_NEAR(len, 1.0f, 1e-4f);
    ASSERT_TRUE(std::isfinite(r.org[0]) && std::isfinite(r.org[1]) && std::isfinite(r.org[2]));
    ASSERT_GT(r.tfar, 0.0f);
  }
  EXPECT_EQ(by_kind[int(RayKind::primary)], stats["rays"]["primary"].get<size_t>());
  EXPECT_EQ(by_kind[int(RayKind::shadow)], stats["rays"]["shadow"].get<size_t>());
  EXPECT_EQ(by_kind[int(RayKind::hemisphere)], stats["rays"]["hemisphere"].get<size_t>());
  EXPECT_GT(by_kind[int(RayKind::hemisphere)], 0u);

  // Cut short by one ray: refused, naming the file.
  const auto path = dir.path() / "rays.log";
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - sizeof(LoggedRay));
  try {
    RayLog::read(path);
    FAIL() << "a truncated log was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icr
