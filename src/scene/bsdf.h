/*
 * bsdf.h: the scattering math of the MTL materials, free of scenes and rays so that it can be
 * tested alone. Directions are unit vectors pointing away from the surface (wo towards the
 * viewer, wi towards where the light comes from); `n` is the unit shading normal on wo's side.
 * - Fresnel reflectance of a smooth dielectric boundary (unpolarised light).
 * - The energy-conserving normalized Phong lobe of Lafortune & Willems 1994,
 *   f(wo, wi) = ks (N + 2) / (2 pi) cos^N(alpha), alpha the angle between wi and wo's mirror
 *   direction, importance-sampled by cos^N(alpha) about that direction.
 * - The ideal mirror (reflectance ks) and the smooth dielectric (index ior: reflection with
 *   Fresnel's F scaled by ks, refraction with 1 - F scaled by tf), each one sampled event.
 */
#pragma once
#include <cstdint>

#include "core/math.h"

namespace icr {

// What a material does besides its diffuse Kd (MTL illum: 0-2 diffuse with an optional Phong
// lobe where Ks > 0; 3 and 5 mirror; 4, 6, 7 and 9 dielectric).
enum class SurfaceKind : uint8_t { diffuse, mirror, dielectric };

// Fraction of light reflected at a smooth boundary. `cos_i` >= 0 on the incident side, `eta`
// the ratio of indices (transmitted side over incident side); 1 at total internal reflection.
float fresnel_dielectric(float cos_i, float eta);

// wo mirrored about n.
inline Vec3 reflect(Vec3 wo, Vec3 n) { return n * (2 * dot(wo, n)) - wo; }

// wo (on n's side) refracted into the other side with `eta` = eta_transmitted / eta_incident;
// false at total internal reflection.
bool refract(Vec3 wo, Vec3 n, float eta, Vec3& wt);

// The normalized Phong lobe. Its albedo at normal incidence is ks exactly (the whole lobe lies
// above the surface there); at oblique incidence part of the lobe falls below it and is lost.
struct PhongLobe {
  Vec3 ks;
  float exponent = 0;  // Ns, >= 0

  Vec3 eval(Vec3 n, Vec3 wo, Vec3 wi) const;     // f, 0 below the surface
  float pdf(Vec3 n, Vec3 wo, Vec3 wi) const;     // per solid angle: (N + 1) / (2 pi) cos^N(alpha)
  // A direction about reflect(wo, n) from two uniform numbers; may lie below the surface.
  Vec3 sample(Vec3 n, Vec3 wo, float u, float v) const;
  // f cos(theta_i) / pdf for a sampled wi: ks (N + 2) / (N + 1) cos(theta_i), 0 below the surface.
  Vec3 weight(Vec3 n, Vec3 wi) const;
};

// One sampled specular event: where the path goes and what it carries (f cos / pdf).
struct SpecularEvent {
  Vec3 wi;
  Vec3 weight;
  bool transmitted = false;
};

inline SpecularEvent mirror_event(Vec3 wo, Vec3 n, Vec3 ks) { return {reflect(wo, n), ks, false}; }

// A smooth dielectric. `entering`: wo lies outside the object (the side its geometric normal
// faces). Reflection is chosen with probability F, so weights are ks and tf (F cancels), and
// radiance crossing into a denser medium is scaled by the squared index ratio (it cancels
// over a path that enters and leaves). `u` uniform in [0, 1).
SpecularEvent dielectric_event(Vec3 wo, Vec3 n, bool entering, float ior, Vec3 ks, Vec3 tf, float u);

}  // namespace icr
