/*
 * test_bsdf.cpp: the scattering math of src/scene/bsdf.h alone, against closed forms:
 * Fresnel's equations at normal incidence, 45 degrees, Brewster's angle and total internal
 * reflection; Snell's law; the normalized Phong lobe's albedo (ks exactly at normal incidence,
 * below it elsewhere), its pdf's normalisation and its sampling weights against the lobe
 * integrated independently; the mirror and dielectric events' weights.
 */
#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/sampling.h"
#include "scene/bsdf.h"

namespace icr {
namespace {

const Vec3 kUp(0, 0, 1);

Vec3 at_angle(float degrees) {
  const float a = degrees * kPi / 180;
  return {std::sin(a), 0, std::cos(a)};
}

TEST(Fresnel, MatchesTheClosedForms) {
  EXPECT_NEAR(fresnel_dielectric(1, 1.5f), 0.04f, 1e-6f);             // ((n - 1) / (n + 1))^2
  EXPECT_NEAR(fresnel_dielectric(1, 1 / 1.5f), 0.04f, 1e-6f);         // the same from inside
  EXPECT_NEAR(fresnel_dielectric(std::cos(kPi / 4), 1.5f), 0.5f * (0.0920162f + 0.0084658f), 2e-5f);
  const float brewster = std::atan(1.5f);  // r_parallel vanishes: F = r_perpendicular^2 / 2
  const float cos_t = std::cos(kPi / 2 - brewster);
  const float r_perp = (std::cos(brewster) - 1.5f * cos_t) / (std::cos(brewster) + 1.5f * cos_t);
  EXPECT_NEAR(fresnel_dielectric(std::cos(brewster), 1.5f), 0.5f * r_perp * r_perp, 1e-6f);
  EXPECT_EQ(fresnel_dielectric(std::cos(0.8f), 1 / 1.5f), 1.0f);     // past the critical angle 41.8 deg
  EXPECT_NEAR(fresnel_dielectric(0, 1.5f), 1.0f, 1e-6f);              // grazing
  EXPECT_EQ(fresnel_dielectric(0.7f, 1.0f), 0.0f);                    // no boundary
}

TEST(Refract, FollowsSnellsLaw) {
  for (float degrees : {0.0f, 20.0f, 45.0f, 80.0f}) {
    const Vec3 wo = at_angle(degrees);
    Vec3 wt;
    ASSERT_TRUE(refract(wo, kUp, 1.5f, wt));
    EXPECT_NEAR(length(wt), 1, 1e-6f);
    EXPECT_LT(wt.z, 0) << "goes through";
    EXPECT_NEAR(1.5f * std::sqrt(1 - wt.z * wt.z), std::sin(degrees * kPi / 180), 1e-5f) << degrees;
    EXPECT_LE(wt.x * wo.x, 0) << "on the far side of the normal";
  }
  Vec3 wt;
  EXPECT_FALSE(refract(at_angle(50), kUp, 1 / 1.5f, wt)) << "total internal reflection";
  const Vec3 r = reflect(at_angle(30), kUp);
  EXPECT_NEAR(r.x, -at_angle(30).x, 1e-6f);
  EXPECT_NEAR(r.z, at_angle(30).z, 1e-6f);
}

// The albedo by integrating f cos over the hemisphere with uniform samples (independent of the
// lobe's own sampling), and by the mean of its sampling weights.
struct Albedo {
  double integrated = 0, sampled = 0;
};
Albedo phong_albedo(const PhongLobe& lobe, Vec3 wo) {
  constexpr int n = 1 << 18;
  Rng rng(5);
  Albedo a;
  for (int i = 0; i < n; ++i) {
    const float z = rng.uniform(), phi = 2 * kPi * rng.uniform(), s = std::sqrt(1 - z * z);
    const Vec3 wi(s * std::cos(phi), s * std::sin(phi), z);
    a.integrated += double(lobe.eval(kUp, wo, wi).y * z) * 2 * kPi;  // uniform pdf 1 / (2 pi)
    const Vec3 sampled = lobe.sample(kUp, wo, rng.uniform(), rng.uniform());
    a.sampled += double(lobe.weight(kUp, sampled).y);
  }
  a.integrated /= n;
  a.sampled /= n;
  return a;
}

TEST(PhongLobe, AlbedoIsKsAtNormalIncidenceAndBelowElsewhere) {
  for (float exponent : {1.0f, 10.0f, 200.0f}) {
    const PhongLobe lobe{Vec3(0.6f), exponent};
    const Albedo normal = phong_albedo(lobe, kUp);
    EXPECT_NEAR(normal.sampled, 0.6, 0.003) << "Ns " << exponent;      // closed form: ks (N+2)/(N+1) E[cos] = ks
    // Uniform samples of a narrow lobe scatter: the independent check only where it is broad.
    if (exponent < 50) {
      EXPECT_NEAR(normal.integrated, 0.6, 0.01) << "Ns " << exponent;
    }
    double previous = normal.sampled;
    for (float degrees : {30.0f, 60.0f, 85.0f}) {
      const Albedo oblique = phong_albedo(lobe, at_angle(degrees));
      EXPECT_LE(oblique.sampled, 0.6 + 0.003) << "Ns " << exponent << " at " << degrees;
      EXPECT_LE(oblique.sampled, previous + 0.003) << "falls with the angle";
      if (exponent < 50) {
        EXPECT_NEAR(oblique.sampled, oblique.integrated, 0.01) << "sample, pdf and eval agree";
      }
      previous = oblique.sampled;
    }
  }
}

TEST(PhongLobe, PdfIntegratesToOneAndMatchesEval) {
  const PhongLobe lobe{Vec3(1), 8};
  const Vec3 wo = at_angle(20);
  constexpr int n = 1 << 18;
  Rng rng(9);
  double sum = 0;
  for (int i = 0; i < n; ++i) {  // over the whole sphere: the lobe before clipping at the surface
    const float z = 2 * rng.uniform() - 1, phi = 2 * kPi * rng.uniform(), s = std::sqrt(1 - z * z);
    sum += double(lobe.pdf(kUp, wo, {s * std::cos(phi), s * std::sin(phi), z})) * 4 * kPi;
  }
  EXPECT_NEAR(sum / n, 1.0, 0.01);
  const Vec3 wi = normalize(Vec3(-0.3f, 0.1f, 0.9f));
  EXPECT_NEAR(lobe.eval(kUp, wo, wi).x * wi.z / lobe.pdf(kUp, wo, wi), lobe.weight(kUp, wi).x, 1e-5f);
  EXPECT_EQ(max_component(lobe.eval(kUp, wo, {0, 0, -1})), 0.0f) << "nothing below the surface";
}

TEST(SpecularEvents, MirrorCarriesKsAndDielectricFresnelsShares) {
  const SpecularEvent mirror = mirror_event(at_angle(40), kUp, Vec3(0.2f, 0.5f, 0.9f));
  EXPECT_EQ(mirror.weight.y, 0.5f);
  EXPECT_NEAR(mirror.wi.x, -at_angle(40).x, 1e-6f);
  const Vec3 ks(0.3f), tf(0.7f);
  const float f = fresnel_dielectric(std::cos(40 * kPi / 180), 1.5f);
  const SpecularEvent reflected = dielectric_event(at_angle(40), kUp, true, 1.5f, ks, tf, 0.99f * f);
  EXPECT_FALSE(reflected.transmitted);
  EXPECT_EQ(reflected.weight.x, 0.3f);
  const SpecularEvent entered = dielectric_event(at_angle(40), kUp, true, 1.5f, ks, tf, 1.01f * f);
  ASSERT_TRUE(entered.transmitted);
  EXPECT_NEAR(entered.weight.x, 0.7f / 2.25f, 1e-6f);
  // Leaving again through a parallel face: the index ratios cancel, tf twice remains.
  const SpecularEvent left = dielectric_event(-entered.wi, kUp, false, 1.5f, ks, tf, 0.999f);
  ASSERT_TRUE(left.transmitted);
  EXPECT_NEAR(entered.weight.x * left.weight.x, 0.49f, 1e-5f);
  EXPECT_NEAR(dot(left.wi, at_angle(40)), -1, 1e-5f) << "parallel to where it came from";
  // Total internal reflection inside: always reflected.
  EXPECT_FALSE(dielectric_event(at_angle(60), kUp, false, 1.5f, ks, tf, 0.999f).transmitted);
}

}  // namespace
}  // namespace icr
