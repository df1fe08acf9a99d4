/*
 * pbr.cpp: see pbr.h.
 */
#include "scene/pbr.h"

#include <algorithm>
#include <cmath>

namespace icr {
namespace {
constexpr float kMirrorRoughness = 0.05f;
constexpr float kMaxExponent = 1e6f;
}  // namespace

float roughness_to_exponent(float roughness) {
  const float r2 = roughness * roughness;
  if (!(r2 > 0)) return kMaxExponent;
  return std::clamp(0.5f / (r2 * r2) - 0.5f, 0.0f, kMaxExponent);
}

float exponent_to_roughness(float exponent) {
  return std::clamp(std::pow(0.5f / (std::max(0.0f, exponent) + 0.5f), 0.25f), 0.0f, 1.0f);
}

void apply_metallic_roughness(Material& m, const MetallicRoughness& p) {
  const Vec3 base = vmax(p.base, Vec3(0));
  const float metallic = std::clamp(p.metallic, 0.0f, 1.0f);
  const float transmission = std::clamp(p.transmission, 0.0f, 1.0f);
  Vec3 diffuse = base * (1 - metallic);
  if (transmission > 0) {
    m.kind = SurfaceKind::dielectric;
    m.ior = p.ior;
    m.ks = Vec3(1);
    m.tf = vmin(base * transmission, Vec3(0.999f));
    m.phong_exponent = 0;
    diffuse = diffuse * (1 - transmission);
  } else {
    // A non-metal's normal-incidence reflectance, ((ior - 1) / (ior + 1))^2: 0.04 at glTF's default 1.5.
    const float f0 = (p.ior - 1) / (p.ior + 1);
    const Vec3 specular = vmax(p.specular, Vec3(0)) * (f0 * f0 * (1 - metallic)) + base * metallic;
    const float exponent = roughness_to_exponent(std::clamp(p.roughness, 0.0f, 1.0f));
    m.phong_exponent = 0;
    if (exponent < 1 || max_component(specular) <= 0) {
      m.kind = SurfaceKind::diffuse;
      m.ks = Vec3(0);
      diffuse = base;
    } else {
      m.kind = p.roughness < kMirrorRoughness ? SurfaceKind::mirror : SurfaceKind::diffuse;
      m.ks = vmin(specular, Vec3(0.999f));
      if (m.kind == SurfaceKind::diffuse) m.phong_exponent = exponent;
    }
  }
  const Vec3 other = m.kind == SurfaceKind::dielectric ? vmax(m.ks, m.tf) : m.ks;
  m.kd_texture_limit = vmax(Vec3(0), Vec3(0.999f) - vmin(other, Vec3(0.999f)));
  m.kd = vmin(diffuse, m.kd_texture_limit);
  if (m.kd_texture >= 0) m.kd_texture_scale = diffuse;
}

SurfaceTerms texel_metallic_roughness(const Material& m, Vec3 base, float metallic, float roughness) {
  base = vmax(base, Vec3(0));
  metallic = std::clamp(std::isfinite(metallic) ? metallic : 0.0f, 0.0f, 1.0f);
  roughness = std::clamp(std::isfinite(roughness) ? roughness : 1.0f, 0.0f, 1.0f);
  SurfaceTerms t;
  Vec3 diffuse = base * (1 - metallic);
  const Vec3 specular = m.dielectric_f0 * (1 - metallic) + base * metallic;
  if (m.kind == SurfaceKind::diffuse) {
    t.exponent = roughness_to_exponent(roughness);
    if (t.exponent < 1) {  // as wide as the diffuse lobe: folded into it
      t.exponent = 0;
      diffuse = base;
    } else {
      t.ks = vmin(specular, Vec3(0.999f));
    }
  } else {
    t.ks = vmin(specular, Vec3(0.999f));
  }
  t.albedo = vmin(diffuse, vmax(Vec3(0), Vec3(0.999f) - t.ks));
  return t;
}

}  // namespace icr
