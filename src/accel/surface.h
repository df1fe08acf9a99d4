/*
 * surface.h: a shading point built from an Embree hit. Surfaces reflect on both sides, so
 * both normals are flipped to face the incoming ray.
 */
#pragma once
#include "accel/accel.h"
#include "scene/scene.h"

namespace icr {

struct SurfacePoint {
  Vec3 p;
  Vec3 ng;      // geometric normal, facing the viewer
  Vec3 ns;      // shading normal, facing the viewer
  Vec3 albedo;
  Vec3 ks;              // the Phong lobe's or the mirror's reflectance here (Scene::terms)
  float exponent = 0;   // the lobe's
  uint32_t tri = 0;
};

// `detail`: full texture detail for camera hits, coarse for secondary hits (see texture.h).
inline SurfacePoint make_surface(const Scene& scene, const Hit& hit, Vec3 ray_dir,
                                 Texture::Detail detail = Texture::Detail::full) {
  SurfacePoint s;
  s.p = hit.position;
  s.tri = hit.tri;
  const bool back = dot(hit.geometric_normal, ray_dir) > 0;
  s.ng = back ? -hit.geometric_normal : hit.geometric_normal;
  Vec3 ns = scene.shading_normal(hit.tri, hit.b1, hit.b2);
  if (dot(ns, s.ng) < 0) ns = -ns;
  s.ns = ns;
  const SurfaceTerms terms = scene.terms(hit.tri, hit.b1, hit.b2, detail);
  s.albedo = terms.albedo;
  s.ks = terms.ks;
  s.exponent = terms.exponent;
  return s;
}

}  // namespace icr
