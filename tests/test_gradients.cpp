/*
 * test_gradients.cpp: the irradiance gradients of a record against finite differences.
 * On the Cornell box floor, records are computed with many rays at a point and at points moved a
 * little either way, and with the normal tilted either way; the gradient's first-order prediction
 * must match the measured central difference (which cancels the second-order term).
 *
 * The same random streams at nearby points do not make the difference noise-free: the moved hits
 * see their light samples from elsewhere, and one seed's difference scattered by +-40% about the
 * mean while the predicted gradient moved by 2%. So both sides are means over kSeeds seeds, and
 * the band is the relative one (25%, plus 0.2% of the irradiance) widened by three standard errors
 * of the measured mean: a gradient of the wrong sign or scale still fails.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "shading_support.h"
#include "support.h"

namespace icr {
namespace {

constexpr int kSeeds = 8;
constexpr int kRays = 32768;

// The mean and standard error of the mean of kSeeds values.
struct Mean {
  double value = 0, standard_error = 0;
};

Mean mean_of(const std::vector<double>& xs) {
  double sum = 0, sum_sq = 0;
  for (double x : xs) sum += x;
  const double mean = sum / double(xs.size());
  for (double x : xs) sum_sq += (x - mean) * (x - mean);
  return {mean, std::sqrt(sum_sq / double(xs.size() - 1) / double(xs.size()))};
}

class Gradients : public ::testing::Test {
 protected:
  // Over kSeeds seeds and each channel: the predicted change (from the record at (p, n)) and the
  // measured central difference (the records at the two displaced points or normals).
  void expect_matches(Vec3 p, Vec3 n, Vec3 p_plus, Vec3 n_plus, Vec3 p_minus, Vec3 n_minus,
                      const std::function<double(const Record&, int)>& predict, const std::string& what) const {
    std::vector<double> predicted[3], measured[3], irradiance[3];
    for (uint32_t seed = 1; seed <= kSeeds; ++seed) {
      const Record r = scene_.record_at(p, n, kRays, seed);
      const Record plus = scene_.record_at(p_plus, n_plus, kRays, seed);
      const Record minus = scene_.record_at(p_minus, n_minus, kRays, seed);
      for (int c = 0; c < 3; ++c) {
        predicted[c].push_back(predict(r, c));
        measured[c].push_back(0.5 * (double(plus.irradiance[c]) - double(minus.irradiance[c])));
        irradiance[c].push_back(r.irradiance[c]);
      }
    }
    for (int c = 0; c < 3; ++c) {
      const Mean m = mean_of(measured[c]);
      const double band = 0.25 * std::fabs(m.value) + 0.002 * mean_of(irradiance[c]).value + 3 * m.standard_error;
      EXPECT_NEAR(mean_of(predicted[c]).value, m.value, band) << what << ", channel " << c;
    }
  }
  test::ShadingScene scene_{test::source_dir() / "scenes" / "cornell.json"};
};

TEST_F(Gradients, TranslationalMatchesFiniteDifferences) {
  const Vec3 p(420, 0.01f, 120), n(0, 1, 0);
  for (Vec3 step : {Vec3(15, 0, 0), Vec3(0, 0, 15)})
    expect_matches(p, n, p + step, n, p - step, n,
                   [step](const Record& r, int c) { return double(dot(step, r.trans_grad[c])); },
                   "step (" + std::to_string(step.x) + ", " + std::to_string(step.z) + ")");
}

TEST_F(Gradients, RotationalMatchesFiniteDifferences) {
  const Vec3 p(420, 60, 120), n(0, 1, 0);  // in the air: a tilted hemisphere must not dip below the floor
  for (Vec3 tilt : {Vec3(0.08f, 0, 0), Vec3(0, 0, -0.08f)}) {
    const Vec3 plus = normalize(n + tilt), minus = normalize(n - tilt);
    // cross(n, plus) is the rotation taking n to plus; the central difference's half-angle axis.
    expect_matches(p, n, p, plus, p, minus,
                   [n, plus](const Record& r, int c) { return double(dot(cross(n, plus), r.rot_grad[c])); },
                   "tilt (" + std::to_string(tilt.x) + ", " + std::to_string(tilt.z) + ")");
  }
}

}  // namespace
}  // namespace icr
