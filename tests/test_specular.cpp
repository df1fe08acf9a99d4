/*
 * test_specular.cpp: mirrors, glass and cut-outs in whole renders, against exact values:
 * - a mirror of reflectance Ks facing an emitter of radiance Ke shows Ks * Ke in every pixel,
 *   and the cache places no record on it (Kd = 0);
 * - a clear slab of index 1.5 at normal incidence, with an emitter of red radiance behind it
 *   and a green sky in front, shows in red what it transmits and in green what it reflects:
 *   Fresnel's R = 0.04 at each face, summed over the inter-reflections that fit in the
 *   camera path's 8 specular events;
 * - a cut-out of coverage 0 (d 0, or a black map_d) is invisible to camera, shadow (sun) and
 *   hemisphere rays: the image equals the one without it, while the opaque one differs; and a
 *   cut-out of coverage 0.5 renders the same image twice.
 */
#include <gtest/gtest.h>

#include "film/image_io.h"
#include "render_support.h"
#include "support.h"

namespace icr {
namespace {

std::string quad_obj(const std::string& mtl, const std::string& material, const Vec3 (&corners)[4]) {
  std::string obj = "mtllib " + mtl + "\nusemtl " + material + "\n";
  for (const Vec3& c : corners)
    obj += "v " + std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z) + "\n";
  return obj + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
}

TEST(Specular, MirrorShowsKsTimesWhatItFaces) {
  test::TempDir dir;
  dir.write("mirror.mtl", "newmtl mirror\nKd 0 0 0\nKs 0.2 0.5 0.8\nillum 3\n");
  dir.write("mirror.obj", quad_obj("mirror.mtl", "mirror", {{-200, 0, -200}, {-200, 0, 200}, {200, 0, 200}, {200, 0, -200}}));
  for (const char* gi : {"none", "ic", "path"}) {
    const auto file = dir.write("scene.json", std::string(R"({
      "camera": {"eye": [0, 1, 3], "look_at": [0, 0, 0], "fov": 30, "width": 24, "height": 16},
      "meshes": [{"file": "mirror.obj"}],
      "quad_lights": [{"corner": [-500, 2, -500], "edge_u": [1000, 0, 0], "edge_v": [0, 0, 1000], "radiance": [2, 3, 4]}],
      "render": {"gi": ")") + gi + R"(", "spp": 4, "path_spp": 4}
    })");
    const auto out = test::render_desc(test::load_desc(file));
    EXPECT_EQ(out.stats.totals.records_created, 0u) << gi << ": no record on a surface without Kd";
    const Film& film = out.film;
    for (const Vec3& p : film.pixels) {
      ASSERT_NEAR(p.x, 0.2f * 2, 1e-5f) << gi;
      ASSERT_NEAR(p.y, 0.5f * 3, 1e-5f) << gi;
      ASSERT_NEAR(p.z, 0.8f * 4, 1e-5f) << gi;
    }
  }
}

TEST(Specular, ClearSlabTransmitsAndReflectsWhatFresnelGives) {
  test::TempDir dir;
  dir.write("glass.mtl", "newmtl glass\nKd 0 0 0\nNi 1.5\nillum 7\n");  // Ks and Tf default to 1
  dir.write("front.obj", quad_obj("glass.mtl", "glass", {{-2, -2, 0.1f}, {2, -2, 0.1f}, {2, 2, 0.1f}, {-2, 2, 0.1f}}));
  dir.write("back.obj", quad_obj("glass.mtl", "glass", {{-2, -2, -0.1f}, {-2, 2, -0.1f}, {2, 2, -0.1f}, {2, -2, -0.1f}}));
  const auto file = dir.write("scene.json", R"({
    "camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "fov": 1, "width": 96, "height": 96},
    "meshes": [{"file": "front.obj"}, {"file": "back.obj"}],
    "quad_lights": [{"corner": [-3, -3, -1], "edge_u": [6, 0, 0], "edge_v": [0, 6, 0], "radiance": [1, 0, 0]}],
    "sky": {"radiance": [0, 1, 0]},
    "render": {"gi": "none", "spp": 16}
  })");
  const Film film = test::render_desc(test::load_desc(file)).film;
  const double r = 0.04;  // ((1.5 - 1) / (1.5 + 1))^2, within 1e-5 at the camera's 0.7 degrees
  double transmitted = 0, reflected = r;
  for (int k = 0; 2 + 2 * k <= 8; ++k) transmitted += (1 - r) * (1 - r) * std::pow(r, 2 * k);
  for (int k = 0; 3 + 2 * k <= 8; ++k) reflected += (1 - r) * (1 - r) * std::pow(r, 2 * k + 1);
  const double samples = double(film.pixels.size()) * 16;
  // Each sample is all or nothing: 4 standard errors of a Bernoulli mean.
  auto band = [&](double p) { return 4 * std::sqrt(p * (1 - p) / samples); };
  const Vec3 mean = film.mean();
  EXPECT_NEAR(mean.x, transmitted, band(transmitted));
  EXPECT_NEAR(mean.y, reflected, band(reflected));
  EXPECT_EQ(mean.z, 0.0f);
  std::printf("slab: transmitted %.5f (Fresnel %.5f), reflected %.5f (Fresnel %.5f)\n", mean.x, transmitted, mean.y,
              reflected);
}

// Floor, a square above it, a sun straight above and a sky; the camera sees both.
Film render_with_square(const test::TempDir& dir, const std::string& square_mtl, const std::string& gi) {
  dir.write("floor.obj", "v -5 0 -5\nv 5 0 -5\nv 5 0 5\nv -5 0 5\nf 1 3 2\nf 1 4 3\n");
  dir.write("square.mtl", "newmtl square\nKd 0.6 0.3 0.2\n" + square_mtl);
  dir.write("square.obj", quad_obj("square.mtl", "square", {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}}));
  const std::string meshes = square_mtl == "none" ? R"([{"file": "floor.obj"}])"
                                                   : R"([{"file": "floor.obj"}, {"file": "square.obj"}])";
  const auto file = dir.write("scene.json", R"({
    "camera": {"eye": [0, 3, 3], "look_at": [0, 0, 0], "fov": 60, "width": 24, "height": 16},
    "meshes": )" + meshes + R"(,
    "sun": {"direction": [0.1, 1, 0], "radiance": [20000, 20000, 20000]},
    "sky": {"radiance": [0.3, 0.3, 0.3]},
    "render": {"gi": ")" + gi + R"(", "spp": 4, "path_spp": 4, "rays_per_record": 64}
  })");
  return test::render_desc(test::load_desc(file)).film;
}

double max_difference(const Film& a, const Film& b) {
  double most = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) most = std::max(most, double(max_component(vmax(a.pixels[i] - b.pixels[i], b.pixels[i] - a.pixels[i]))));
  return most;
}

TEST(Cutout, AlphaZeroIsInvisibleToEveryRayKind) {
  test::TempDir dir;
  Film black(4, 4);
  write_image(dir.path() / "black.png", black);
  for (const char* gi : {"ic", "path"}) {
    const Film without = render_with_square(dir, "none", gi);
    const Film opaque = render_with_square(dir, "d 1\n", gi);
    EXPECT_GT(max_difference(opaque, without), 0.1) << gi << ": the opaque square must show";
    EXPECT_LT(max_difference(render_with_square(dir, "d 0\n", gi), without), 1e-6) << gi << ": d 0";
    EXPECT_LT(max_difference(render_with_square(dir, "map_d black.png\n", gi), without), 1e-6) << gi << ": map_d";
  }
}

TEST(Cutout, PartialCoverageIsReproducible) {
  test::TempDir dir;
  const Film once = render_with_square(dir, "d 0.5\n", "ic");
  const Film again = render_with_square(dir, "d 0.5\n", "ic");
  EXPECT_EQ(max_difference(once, again), 0.0);
  EXPECT_GT(max_difference(once, render_with_square(dir, "none", "ic")), 0.01) << "half the square shows";
}

}  // namespace
}  // namespace icr
