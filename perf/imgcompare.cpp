/*
 * imgcompare.cpp: icrender-compare, the one image comparison of the perf/ scripts (perflib.compare)
 * and for checking references by hand:
 *
 *   icrender-compare A B [--clamp C] [--minus-a A2] [--minus-b B2] [--shrink-b K] [--mask M --mask-max T]
 *                        [--write-mean OUT]
 *
 * Prints the RMSE between A and B, each pixel value clamped to [0, C] first (default 1, the
 * pbrt-v2 comparison's convention; icr::rmse), and both images' means, as one line of JSON.
 *   --minus-a A2, --minus-b B2: compare A - A2 and/or B - B2 instead (e.g. an image's indirect
 *     part: the image minus a --gi none render at the same seed and spp);
 *   --shrink-b K: B first averaged over K x K pixel blocks (a reference rendered K times larger);
 *   --mask M --mask-max T: only the pixels where M's largest channel is at most T;
 *   --write-mean OUT: also write (A + B) / 2, unclamped, to OUT (a reference from two halves).
 * JSON: rmse; rmse_srgb (the same after both are clamped to [0, 1] and sRGB-encoded: the error as
 * a screen shows it); rmse_blotch (RMSE after both are clamped, then box-filtered to 1/8 of their size, the
 * edge blocks over the pixels they hold: pixel noise averages out there, interpolation errors
 * remain); mean_a, mean_b (mean of the channels over the compared pixels), min_a, max_a, min_b,
 * max_b (over channels and compared pixels), pixels, kept (pixels compared), negative_a,
 * negative_b (compared pixels with a channel below -1e-4). Exit 1 on unreadable or mismatched
 * images, 2 on bad usage.
 */
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "film/film.h"
#include "film/image_io.h"

namespace {

constexpr const char* kUsage =
    "usage: icrender-compare A B [--clamp C] [--minus-a A2] [--minus-b B2] [--shrink-b K] [--mask M --mask-max T] "
    "[--write-mean OUT]\n";

void require_size(const icr::Film& f, const icr::Film& like, const std::string& what) {
  if (f.width != like.width || f.height != like.height)
    icr::fail(what + ": " + std::to_string(f.width) + "x" + std::to_string(f.height) + ", expected " +
              std::to_string(like.width) + "x" + std::to_string(like.height));
}

icr::Film minus(const icr::Film& a, const std::string& path, const std::string& option) {
  const icr::Film b = icr::read_image(path);
  require_size(b, a, option + " " + path);
  icr::Film out = a;
  for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] -= b.pixels[i];
  return out;
}

icr::Film shrink(const icr::Film& f, int k) {
  if (f.width % k != 0 || f.height % k != 0)
    icr::fail("--shrink-b " + std::to_string(k) + ": B's size is not a multiple of it");
  icr::Film out(f.width / k, f.height / k);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      icr::Vec3 sum;
      for (int dy = 0; dy < k; ++dy)
        for (int dx = 0; dx < k; ++dx) sum += f.at(x * k + dx, y * k + dy);
      out.at(x, y) = sum / float(k * k);
    }
  return out;
}

// f averaged over k x k blocks, the last row and column of blocks over the pixels they hold.
icr::Film box_filter(const icr::Film& f, int k) {
  icr::Film out((f.width + k - 1) / k, (f.height + k - 1) / k);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      icr::Vec3 sum;
      int n = 0;
      for (int dy = 0; dy < k && y * k + dy < f.height; ++dy)
        for (int dx = 0; dx < k && x * k + dx < f.width; ++dx, ++n) sum += f.at(x * k + dx, y * k + dy);
      out.at(x, y) = sum / float(n);
    }
  return out;
}

icr::Film clamped(const icr::Film& f, float c) {
  icr::Film out = f;
  for (icr::Vec3& p : out.pixels)
    for (int k = 0; k < 3; ++k) p[k] = std::clamp(p[k], 0.0f, c);
  return out;
}

icr::Film srgb_encoded(const icr::Film& f) {
  icr::Film out = f;
  for (icr::Vec3& p : out.pixels)
    for (int c = 0; c < 3; ++c) p[c] = icr::linear_to_srgb(std::clamp(p[c], 0.0f, 1.0f));
  return out;
}

constexpr int kBlotchBlock = 8;

struct Summary {
  double sum = 0, min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  size_t negative = 0;
  void add(const icr::Vec3& p) {
    for (int c = 0; c < 3; ++c) {
      sum += p[c];
      min = std::min(min, double(p[c]));
      max = std::max(max, double(p[c]));
    }
    if (std::min(p.x, std::min(p.y, p.z)) < -1e-4f) ++negative;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string minus_a, minus_b, mask_path, mean_path;
  float clamp = 1.0f, mask_max = std::numeric_limits<float>::infinity();
  int shrink_b = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg.rfind("--", 0) != 0) {
      positional.push_back(arg);
    } else if (has_value && arg == "--clamp") {
      clamp = std::strtof(argv[++i], nullptr);
    } else if (has_value && arg == "--minus-a") {
      minus_a = argv[++i];
    } else if (has_value && arg == "--minus-b") {
      minus_b = argv[++i];
    } else if (has_value && arg == "--shrink-b") {
      shrink_b = std::atoi(argv[++i]);
    } else if (has_value && arg == "--mask") {
      mask_path = argv[++i];
    } else if (has_value && arg == "--write-mean") {
      mean_path = argv[++i];
    } else if (has_value && arg == "--mask-max") {
      mask_max = std::strtof(argv[++i], nullptr);
    } else {
      std::fprintf(stderr, "icrender-compare: unknown option or missing value: %s\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (positional.size() != 2 || shrink_b < 1 || !(clamp > 0)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    icr::Film a = icr::read_image(positional[0]), b = icr::read_image(positional[1]);
    if (shrink_b > 1) b = shrink(b, shrink_b);
    require_size(b, a, "B " + positional[1] + (shrink_b > 1 ? " shrunk" : ""));
    if (!mean_path.empty()) {
      icr::Film mean = a;
      for (size_t i = 0; i < mean.pixels.size(); ++i) mean.pixels[i] = (a.pixels[i] + b.pixels[i]) * 0.5f;
      icr::write_image(mean_path, mean);
    }
    if (!minus_a.empty()) a = minus(a, minus_a, "--minus-a");
    if (!minus_b.empty()) b = minus(b, minus_b, "--minus-b");
    std::vector<bool> keep(a.pixels.size(), true);
    if (!mask_path.empty()) {
      const icr::Film m = icr::read_image(mask_path);
      require_size(m, a, "--mask " + mask_path);
      for (size_t i = 0; i < keep.size(); ++i) keep[i] = icr::max_component(m.pixels[i]) <= mask_max;
    }
    const size_t kept = size_t(std::count(keep.begin(), keep.end(), true));
    if (kept == 0) icr::fail("--mask " + mask_path + ": no pixel is at most --mask-max");
    // Pixels left out become 0 in both images, so they add nothing to icr::rmse's sum; its mean
    // over all pixels is then rescaled to the pixels compared.
    Summary sa, sb;
    for (size_t i = 0; i < keep.size(); ++i) {
      if (keep[i]) {
        sa.add(a.pixels[i]);
        sb.add(b.pixels[i]);
      } else {
        a.pixels[i] = b.pixels[i] = icr::Vec3(0.0f);
      }
    }
    const double scale = std::sqrt(double(keep.size()) / double(kept));
    const double rmse = icr::rmse(a, b, clamp) * scale;
    const double rmse_srgb = icr::rmse(srgb_encoded(a), srgb_encoded(b)) * scale;
    const double rmse_blotch = icr::rmse(box_filter(clamped(a, clamp), kBlotchBlock), box_filter(clamped(b, clamp), kBlotchBlock), clamp) * scale;
    std::printf("{\"rmse\": %.9g, \"rmse_srgb\": %.9g, \"rmse_blotch\": %.9g, \"mean_a\": %.9g, \"mean_b\": %.9g, \"min_a\": %.9g, \"max_a\": %.9g, "
                "\"min_b\": %.9g, \"max_b\": %.9g, \"pixels\": %zu, \"kept\": %zu, \"negative_a\": %zu, "
                "\"negative_b\": %zu}\n",
                rmse, rmse_srgb, rmse_blotch, sa.sum / double(3 * kept), sb.sum / double(3 * kept), sa.min, sa.max, sb.min, sb.max,
                keep.size(), kept, sa.negative, sb.negative);
  } catch (const icr::InputError& e) {
    std::fprintf(stderr, "icrender-compare: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "icrender-compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
