/*
 * film.cpp: see film.h.
 */
#include "film/film.h"

#include <stdexcept>

namespace icr {

Vec3 Film::mean() const {
  double s[3] = {0, 0, 0};
  for (const Vec3& p : pixels)
    for (int c = 0; c < 3; ++c) s[c] += p[c];
  const double n = double(std::max<size_t>(1, pixels.size()));
  return {float(s[0] / n), float(s[1] / n), float(s[2] / n)};
}

double rmse(const Film& a, const Film& b, float clamp) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("rmse: image sizes differ");
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = std::clamp(a.pixels[i][c], 0.0f, clamp) - std::clamp(b.pixels[i][c], 0.0f, clamp);
      sum += d * d;
    }
  return std::sqrt(sum / double(3 * std::max<size_t>(1, a.pixels.size())));
}

}  // namespace icr
