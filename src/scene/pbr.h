/*
 * pbr.h: the metallic-roughness model of glTF 2.0 (and of MTL's PBR terms Pm, Pr) mapped onto
 * the material model (scene.h): a diffuse part, a normalized Phong lobe, a mirror or a smooth
 * dielectric. Parameters: base colour B (linear), metallic m and roughness r in [0, 1],
 * transmission t in [0, 1] and index of refraction.
 * - t > 0: a smooth dielectric with transmission scale B t, Fresnel scale 1, diffuse B (1 - t)(1 - m).
 * - Otherwise the specular colour is S = F0 s (1 - m) + B m and the diffuse colour B (1 - m),
 *   F0 = ((ior - 1) / (ior + 1))^2 (0.04 at 1.5) and s KHR_materials_specular's colour times
 *   factor (1 without it);
 *   the lobe's exponent is N = 0.5 / r^4 - 0.5, the Phong width of a GGX lobe of alpha = r^2
 *   (Blinn's exponent 2 / alpha^2 - 2, a quarter of it about the mirror direction).
 *   N < 1 (r above 0.73): the lobe is as wide as the diffuse one and is folded into it, Kd = B;
 *   r < 0.05 (N above 8e4): a mirror of reflectance S; else the Phong lobe S with exponent N.
 * Kd + Ks stays below 1 in every channel (the diffuse part is scaled down).
 *
 * A metallicRoughnessTexture (metal m = metallicFactor x B, roughness r = roughnessFactor x G)
 * is mapped per texel the same way (texel_metallic_roughness), within what the material model
 * holds: the material's kind is one for all its texels, chosen from the factors (a mirror where
 * roughnessFactor < 0.05, else a Phong-lobe material), so a lobe material's texels take their
 * own S, N and diffuse colour (a texel of N < 1 folds its lobe into the diffuse part, Kd = B;
 * a texel below r = 0.05 keeps a lobe of N up to 1e6 rather than becoming a mirror), and a
 * mirror's texels their own S and diffuse colour. A texture on a transmissive material is not
 * carried (its factors are).
 */
#pragma once
#include "scene/scene.h"

namespace icr {

struct MetallicRoughness {
  Vec3 base{1, 1, 1};
  float metallic = 1, roughness = 1;
  float transmission = 0, ior = 1.5f;
  Vec3 specular{1, 1, 1};  // KHR_materials_specular: specularFactor x specularColorFactor, scales 0.04
};

// The lobe exponent of roughness r (0 -> infinity).
float roughness_to_exponent(float roughness);
// The inverse, for an MTL that gives Ns but no Pr.
float exponent_to_roughness(float exponent);

// Sets kind, kd, ks, phong_exponent, ior, tf and, for a base colour texture (kd_texture set
// before), kd_texture_scale and kd_texture_limit; `base` then scales the texture's colour.
void apply_metallic_roughness(Material& m, const MetallicRoughness& p);

// With a metallicRoughnessTexture: the terms at a texel of base colour `base`, metal and
// roughness (the factors applied), for material m (kind, dielectric_f0 set by
// apply_metallic_roughness's caller).
SurfaceTerms texel_metallic_roughness(const Material& m, Vec3 base, float metallic, float roughness);

}  // namespace icr
