/*
 * imgcompare.cpp: icrender-compare A B [--clamp C]: prints the RMSE between two images (each
 * pixel clamped to [0, C] first, default 1, the pbrt-v2 comparison's convention) and both means.
 * Used by the perf/ scripts and for checking references by hand.
 */
#include <cstdio>
#include <cstdlib>
#include <string>

#include "film/film.h"
#include "film/image_io.h"
#include "core/error.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: icrender-compare A B [--clamp C]\n");
    return 2;
  }
  float clamp = 1.0f;
  if (argc == 5 && std::string(argv[3]) == "--clamp") clamp = std::strtof(argv[4], nullptr);
  try {
    const icr::Film a = icr::read_image(argv[1]), b = icr::read_image(argv[2]);
    if (a.width != b.width || a.height != b.height) {
      std::fprintf(stderr, "icrender-compare: sizes differ\n");
      return 1;
    }
    const icr::Vec3 ma = a.mean(), mb = b.mean();
    std::printf("{\"rmse\": %.6f, \"mean_a\": %.6f, \"mean_b\": %.6f}\n", icr::rmse(a, b, clamp),
                (ma.x + ma.y + ma.z) / 3, (mb.x + mb.y + mb.z) / 3);
  } catch (const icr::InputError& e) {
    std::fprintf(stderr, "icrender-compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
