/*
 * test_furnace.cpp: the analytic furnace. Inside a closed sphere whose inner surface emits
 * radiance Le and reflects diffusely with albedo rho, every point sees radiance
 *   L = Le * (1 + rho + rho^2 + ... + rho^(B+1))
 * with B indirect bounces (Le seen directly, rho Le through direct lighting, one more rho per
 * bounce). Direct lighting of a sphere by its own surface is exact under area sampling
 * (cos * cos' / d^2 = 1 / (4 R^2) everywhere), so only tessellation and cache error remain.
 */
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

// An icosphere of radius 1, subdivided `levels` times, wound so its normals point inwards.
std::string inward_sphere_obj(int levels) {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;
  const float t = (1 + std::sqrt(5.0f)) / 2;
  for (Vec3 p : {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
                 Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)})
    v.push_back(normalize(p));
  f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
       {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      v.push_back(normalize((v[size_t(a)] + v[size_t(b)]) * 0.5f));
      return mid[key] = int(v.size() - 1);
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& [a, b, c] : f) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = next;
  }
  std::ostringstream obj;
  obj << "mtllib furnace.mtl\nusemtl furnace\n";
  for (const Vec3& p : v) obj << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& [a, b, c] : f) obj << "f " << a + 1 << " " << c + 1 << " " << b + 1 << "\n";  // reversed: inward
  return obj.str();
}

constexpr float kLe = 0.5f, kRho = 0.6f;

SceneDesc furnace_scene(const test::TempDir& dir, const std::string& gi, int bounces) {
  dir.write("furnace.obj", inward_sphere_obj(4));
  std::ostringstream mtl;
  mtl << "newmtl furnace\nKd " << kRho << " " << kRho << " " << kRho << "\nKe " << kLe << " " << kLe << " " << kLe << "\n";
  dir.write("furnace.mtl", mtl.str());
  const auto scene = dir.write("furnace.json", R"({
    "camera": {"eye": [0.1, 0.05, 0.2], "look_at": [1, 0.3, -0.4], "fov": 60, "width": 48, "height": 32},
    "meshes": [{"file": "furnace.obj"}],
    "render": {"spp": 4, "light_samples": 2, "gi": ")" + gi + R"(", "bounces": )" + std::to_string(bounces) +
                                                 R"(, "rays_per_record": 256, "path_spp": 16}
  })");
  return test::load_desc(scene);
}

float expected_radiance(int bounces) {
  float sum = 0, term = kLe;
  for (int k = 0; k <= bounces + 1; ++k, term *= kRho) sum += term;
  return sum;
}

// The mean must match the analytic value within `tolerance`; single pixels scatter more
// because flat facets near a pixel's point break the sphere's constant cos cos' / d^2.
void expect_uniform(const Film& film, float expected, float tolerance) {
  const Vec3 mean = film.mean();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], expected, tolerance * expected) << "channel " << c;
  double squares = 0;
  for (const Vec3& p : film.pixels) squares += double((p.y - expected) * (p.y - expected));
  const double relative_rms = std::sqrt(squares / double(film.pixels.size())) / expected;
  EXPECT_LT(relative_rms, 5 * tolerance) << "pixels scatter too far around the analytic value";
}

TEST(Furnace, DirectLightingOnlyGivesLeTimesOnePlusRho) {
  test::TempDir dir;
  expect_uniform(test::render_desc(furnace_scene(dir, "none", 0)).film, expected_radiance(0), 0.01f);
}

TEST(Furnace, IrradianceCacheOneBounce) {
  test::TempDir dir;
  const auto out = test::render_desc(furnace_scene(dir, "ic", 1));
  expect_uniform(out.film, expected_radiance(1), 0.01f);
  EXPECT_GT(out.stats.totals.records_created, 0u);
}

TEST(Furnace, IrradianceCacheTwoBounces) {
  test::TempDir dir;
  expect_uniform(test::render_desc(furnace_scene(dir, "ic", 2)).film, expected_radiance(2), 0.01f);
}

TEST(Furnace, PathReferenceTwoBounces) {
  test::TempDir dir;
  expect_uniform(test::render_desc(furnace_scene(dir, "path", 2)).film, expected_radiance(2), 0.01f);
}

// A floor under a uniform sky of radiance L: it sees nothing but sky, so E = pi L exactly and
// the floor's radiance is rho L, whether the sky is sampled directly (--gi none), arrives
// through the cache's escaping hemisphere rays (--gi ic) or through escaping paths.
TEST(Furnace, FloorUnderUniformSky) {
  for (const char* gi : {"none", "ic", "path"}) {
    test::TempDir dir;
    dir.write("floor.obj", "v -50 0 -50\nv 50 0 -50\nv 50 0 50\nv -50 0 50\nf 1 3 2\nf 1 4 3\n");
    const auto file = dir.write("sky.json", std::string(R"({
      "camera": {"eye": [0, 2, 0.01], "look_at": [0, 0, 0], "fov": 40, "width": 32, "height": 24},
      "meshes": [{"file": "floor.obj", "default_kd": [0.5, 0.5, 0.5]}],
      "sky": {"radiance": [0.8, 0.8, 0.8]},
      "render": {"gi": ")") + gi + R"(", "spp": 4, "path_spp": 4, "rays_per_record": 128}
    })");
    const Film film = test::render_desc(test::load_desc(file)).film;
    const Vec3 mean = film.mean();
    const float tolerance = std::string(gi) == "none" ? 0.02f : 1e-3f;  // cosine-sampled visibility is noisy
    EXPECT_NEAR(mean.y, 0.5f * 0.8f, tolerance * 0.4f) << gi;
  }
}

}  // namespace
}  // namespace icr
