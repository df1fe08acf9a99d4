/*
 * lights.h: direct lighting from the scene's emitters.
 * - Area lights: every triangle with emission Ke (from the MTL or a quad light), one-sided, in
 *   connected groups (emitter_groups.h) chosen by what they can give the point. A group that
 *   fills its bounding sphere (a tessellated sphere light) is sampled uniformly in the cone of
 *   directions that sphere subtends: an occlusion ray up to the sphere, then a closest-hit ray
 *   through it that must meet the group's front side. Other groups, and points within 1.05
 *   radii of a sphere, are sampled by area with a power-proportional choice of triangle and a
 *   shadow ray.
 * - Sun: a distant disc of given angular radius and radiance, sampled uniformly in its cone: the
 *   scene file's, else the one its glTF meshes bring (Scene::sun).
 * - Point and spot lights (Scene::point_lights): delta lights, every one with a shadow ray per
 *   sample, E = I cos / d^2, a spot's falloff t^2 with t rising linearly in cos from its outer
 *   cone to its inner one (KHR_lights_punctual's). Light sampling is the only way to them: a
 *   glossy lobe sees them through point_reflected (its value at the light's direction, no MIS),
 *   paths after a mirror or a dielectric never meet them.
 * - Sky: constant radiance over the whole sphere of directions, cosine-sampled.
 * All estimators return irradiance E (RGB) at a point; outgoing diffuse radiance is kd/pi * E.
 *
 * For a BSDF other than the diffuse one (a glossy lobe, whose own sampling is weighed against
 * these by multiple importance sampling), each kind is also a strategy giving a direction, the
 * radiance along it and its pdf per solid angle; the pdfs of a direction found by another
 * sampler (a lobe's ray that hits an emitter or escapes) follow from the same construction.
 */
#pragma once
#include <algorithm>
#include <vector>

#include "accel/accel.h"
#include "core/math.h"
#include "light/emitter_groups.h"
#include "scene/scene.h"

namespace icr {

// Three unit-interval numbers for one light sample: (u, v) stratified over the unit square,
// which place the point on the chosen group (u also choosing its triangle:
// EmitterGroups::triangle_by_power), and `pick`, which chooses the emitter group.
struct LightSample {
  float u, v, pick;
};

class Lights {
 public:
  // The scene's emissive triangles and point lights, plus the scene file's sun (else the
  // scene's) and uniform sky radiance.
  Lights(const Scene& scene, const Accel& accel, const SunDesc& sun, Vec3 sky);

  // Whether next-event estimation includes the sky. The sky is smooth, low-frequency light:
  // wherever a hemisphere estimate (cache record or path) is taken at a point, the sky comes
  // in through that estimate's escaping rays instead, so the cache interpolates it noise-free;
  // only where no such estimate follows is it sampled directly.
  enum class Sky { sampled, via_hemisphere };

  // Direct irradiance at p on the side of unit normal n; `ng` is the geometric normal on the
  // same side (for ray offsets).
  Vec3 irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts, Sky sky = Sky::sampled) const;

  bool empty() const {
    return groups_.empty() && !sun_.enabled && scene_.point_lights.empty() && sky_.x <= 0 && sky_.y <= 0 && sky_.z <= 0;
  }
  size_t emitter_triangles() const { return groups_.triangles().size(); }
  size_t light_count() const;  // emitter groups + sun + sky, for --stats
  const EmitterGroups& emitter_groups() const { return groups_; }
  Vec3 sky() const { return sky_; }
  // Radiance that a ray escaping in unit direction `dir` sees: the sky, plus the sun's disc
  // where `dir` falls in it (for rays after a specular event, which no light sample covers).
  Vec3 escaped(Vec3 dir) const {
    const bool sun = sun_.enabled && dot(dir, sun_.direction) >= sun_cos_max_;
    return sun ? sky_ + sun_.radiance : sky_;
  }
  // The radiance a Phong lobe at p (unit shading normal n, geometric ng, both on wo's side)
  // reflects towards wo from the point and spot lights: sum of f(wo, wi) I falloff cos / d^2,
  // one shadow ray per light the lobe gives weight to. A delta light has no pdf for a lobe's
  // ray to meet it by, so this is its whole contribution (no MIS weight).
  Vec3 point_reflected(const PhongLobe& lobe, Vec3 wo, Vec3 p, Vec3 n, Vec3 ng, RayCounts& counts) const;
  // Emitted radiance seen from direction `toward_viewer` off triangle `tri` (one-sided).
  Vec3 emitted(uint32_t tri, Vec3 toward_viewer) const;

  // The emitter kinds as sampling strategies for light arriving in one direction.
  enum class Strategy { area, sun, sky };
  // A direction proposed by a strategy; what arrives along it takes a ray (radiance_along), so
  // that a caller whose BSDF gives it no weight casts none.
  struct DirectionSample {
    Vec3 wi;
    float pdf = 0;  // per solid angle; 0: the strategy gave no direction
    Strategy kind = Strategy::area;
    uint32_t group = 0;   // area: the chosen group
    uint32_t tri = 0;     // area, by triangle: the emitter triangle
    bool cone = false;    // area: sampled through the group's bounding cone
    Vec3 origin;          // area: the cone's ray origin, or the point on the triangle
    float distance = 0;   // area, cone: from origin to the group's centre
  };
  bool has(Strategy k) const;
  // One direction from strategy k at p (unit shading normal n, geometric ng on its side); the
  // directions lie above both tangent planes.
  DirectionSample sample_direction(Strategy k, Vec3 p, Vec3 n, Vec3 ng, const LightSample& s) const;
  // The radiance arriving at p along a sampled direction: 0 where something blocks it.
  Vec3 radiance_along(const DirectionSample& d, Vec3 p, Vec3 ng, RayCounts& counts) const;
  // The area strategy's pdf at (p, n, ng) for the direction wi of a ray that reached emissive
  // triangle `tri` at `q`.
  float area_pdf(Vec3 p, Vec3 n, Vec3 ng, uint32_t tri, Vec3 q, Vec3 wi) const;
  // The sun's pdf for direction wi (1 / its solid angle inside its disc, else 0), and the sky's
  // (cosine about n).
  float sun_pdf(Vec3 wi) const { return sun_.enabled && dot(wi, sun_.direction) >= sun_cos_max_ ? 1 / sun_solid_angle_ : 0; }
  float sky_pdf(Vec3 n, Vec3 wi) const { return std::max(0.0f, dot(n, wi)) * (1 / kPi); }
  Vec3 sun_radiance() const { return sun_.enabled ? sun_.radiance : Vec3(0); }

 private:
  Vec3 area_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const;
  Vec3 cone_irradiance(const GroupChoice& choice, Vec3 p, Vec3 n, Vec3 ng, const LightSample& s,
                       RayCounts& counts) const;
  Vec3 triangle_irradiance(const GroupChoice& choice, Vec3 p, Vec3 n, Vec3 ng, const LightSample& s,
                           RayCounts& counts) const;
  Vec3 sun_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const;
  Vec3 point_irradiance(Vec3 p, Vec3 n, Vec3 ng, RayCounts& counts) const;
  Vec3 sky_irradiance(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s, RayCounts& counts) const;
  DirectionSample area_direction(Vec3 p, Vec3 n, Vec3 ng, const LightSample& s) const;
  // Whether group g is sampled through its bounding cone from p, and the cone's 1 - cos there.
  bool cone_from(const EmitterGroup& g, Vec3 p) const;
  float cone_one_minus_cos(const EmitterGroup& g, Vec3 origin) const;

  const Scene& scene_;
  const Accel& accel_;
  EmitterGroups groups_;
  SunDesc sun_;
  Frame sun_frame_{Vec3(0, 1, 0)};
  float sun_cos_max_ = 1, sun_solid_angle_ = 0;
  Vec3 sky_;
};

}  // namespace icr
