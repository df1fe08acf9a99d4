/*
 * accel.cpp: see accel.h.
 */
#include "accel/accel.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "core/rng.h"

namespace icr {
namespace {

// Embree's high-quality build (spatial splits) takes 2 to 3 times the medium one's time. Below
// this many triangles it is cheap and its tree traces faster (much faster on scenes of long thin
// triangles); above it, the build's extra seconds outweigh what its tree saves at the ray counts
// of the renders here (perf/results/load.md).
constexpr size_t kHighQualityMaxTriangles = 200000;

bool valid_direction(Vec3 d) { return is_finite(d) && dot(d, d) > 1e-20f; }

// A uniform number in [0, 1) from the triangle and the ray's origin and direction: a cut-out
// of coverage d stops the same ray every time (images stay reproducible) and a fraction d of
// rays overall.
float cutout_threshold(uint32_t tri, const float (&ray)[6]) {
  uint32_t h = hash_u32(tri ^ 0x7f4a7c15u);
  for (float f : ray) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    h = hash_combine(h, bits);
  }
  return float(h >> 8) * (1.0f / 16777216.0f);
}

// Embree's intersection and occlusion filter: a hit on a cut-out is dropped where the ray's
// threshold is at or above the coverage there, so camera, shadow and hemisphere rays see it alike.
void cutout_filter(const RTCFilterFunctionNArguments* args) {
  const auto* scene = static_cast<const Scene*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const uint32_t tri = RTCHitN_primID(args->hit, args->N, i);
    if (!scene->material(tri).cutout()) continue;
    const float coverage = scene->alpha(tri, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
    if (coverage >= 1) continue;
    const float ray[6] = {RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                          RTCRayN_org_z(args->ray, args->N, i), RTCRayN_dir_x(args->ray, args->N, i),
                          RTCRayN_dir_y(args->ray, args->N, i), RTCRayN_dir_z(args->ray, args->N, i)};
    if (!(coverage > cutout_threshold(tri, ray))) args->valid[i] = 0;
  }
}

}  // namespace

Accel::Accel(const Scene& scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  rtcSetDeviceErrorFunction(device_, record_error, &errors_);
  rtc_scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(rtc_scene_, scene.triangle_count() <= kHighQualityMaxTriangles ? RTC_BUILD_QUALITY_HIGH
                                                                                       : RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), scene.positions.size()));
  if (!vertices) fail_building(geom, "allocating the vertex buffer");
  for (size_t i = 0; i < scene.positions.size(); ++i) {
    vertices[3 * i] = scene.positions[i].x;
    vertices[3 * i + 1] = scene.positions[i].y;
    vertices[3 * i + 2] = scene.positions[i].z;
  }
  auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), scene.triangle_count()));
  if (!triangles) fail_building(geom, "allocating the index buffer");
  std::memcpy(triangles, scene.indices.data(), scene.indices.size() * sizeof(uint32_t));
  if (scene.has_cutouts()) {  // only then: a filter costs a call per candidate hit
    rtcSetGeometryUserData(geom, const_cast<Scene*>(&scene));
    rtcSetGeometryIntersectFilterFunction(geom, cutout_filter);
    rtcSetGeometryOccludedFilterFunction(geom, cutout_filter);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(rtc_scene_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(rtc_scene_);
  throw_if_failed("building the acceleration structure");
  corners_.resize(3 * scene.triangle_count());
  for (size_t t = 0; t < scene.triangle_count(); ++t)
    for (int c = 0; c < 3; ++c) corners_[3 * t + size_t(c)] = scene.vertex(t, c);
  // Offsets scale with the scene's coordinates: float error grows with |p|.
  offset_scale_ = 2e-5f * std::max(1e-3f, max_abs_component(vmax(-scene.bounds.lo, scene.bounds.hi)));
}

void Accel::record_error(void* log, RTCError code, const char* message) {
  if (code == RTC_ERROR_NONE) return;
  auto* errors = static_cast<ErrorLog*>(log);
  const std::lock_guard<std::mutex> lock(errors->mutex);  // Embree may call from its own threads
  if (errors->first.empty()) errors->first = message ? message : "error code " + std::to_string(int(code));
}

void Accel::fail_building(RTCGeometry geometry, const char* step) {
  rtcReleaseGeometry(geometry);
  throw_if_failed(step);
  throw std::runtime_error(std::string("Embree, ") + step + ": failed");
}

void Accel::throw_if_failed(const char* step) {
  const std::lock_guard<std::mutex> lock(errors_.mutex);
  if (!errors_.first.empty()) throw std::runtime_error(std::string("Embree, ") + step + ": " + errors_.first);
}

Accel::~Accel() {
  if (rtc_scene_) rtcReleaseScene(rtc_scene_);
  if (device_) rtcReleaseDevice(device_);
}

Vec3 Accel::offset_origin(Vec3 p, Vec3 n, Vec3 dir) const {
  const float side = dot(n, dir) >= 0 ? 1.0f : -1.0f;
  return p + n * (side * offset_scale_);
}

bool Accel::segment_occluded(Vec3 p, Vec3 n, Vec3 q, RayKind kind, RayCounts& counts) const {
  const Vec3 origin = offset_origin(p, n, q - p);
  const Vec3 to = q - origin;
  const float dist = length(to);
  const float tfar = dist * (1 - 1e-5f) - 2 * offset_scale_;
  if (!(tfar > 0)) return false;  // q is within the offset: nothing fits between
  return occluded(origin, to / dist, tfar, kind, counts);
}

// A ray Embree may see (finite origin, valid direction), counted and logged as cast. Inlined:
// called, its Vec3 arguments go through the stack in pieces that the next load straddles (a
// store-forwarding stall).
[[gnu::always_inline]] inline bool Accel::accept(const Vec3& o, const Vec3& d, float tfar, RayKind kind, bool occlusion,
                                                 RayCounts& counts) const {
  if (!valid_direction(d) || !is_finite(o)) return false;
  counts.add(kind);
  if (ray_log_) ray_log_->add(o, d, tfar, int(kind), occlusion);
  return true;
}

namespace {

RTCRayHit embree_ray_hit(Vec3 o, Vec3 d, float tfar) {
  RTCRayHit rh;
  rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
  rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = tfar;
  rh.ray.mask = 0xffffffffu;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

void Accel::complete_hit(const RTCRayHit& rh, Hit& hit) const {
  hit.t = rh.ray.tfar;
  hit.tri = rh.hit.primID;
  hit.b1 = rh.hit.u;
  hit.b2 = rh.hit.v;
  const Vec3* corner = &corners_[3 * size_t(hit.tri)];
  const Vec3 a = corner[0], b = corner[1], c = corner[2];
  hit.position = a * (1 - hit.b1 - hit.b2) + b * hit.b1 + c * hit.b2;
  hit.geometric_normal = normalize(cross(b - a, c - a));
}

bool Accel::intersect(Vec3 o, Vec3 d, float tfar, Hit& hit, RayKind kind, RayCounts& counts) const {
  if (!accept(o, d, tfar, kind, false, counts)) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = embree_ray_hit(o, d, tfar);
  rtcIntersect1(rtc_scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  complete_hit(rh, hit);
  return true;
}

void Accel::intersect_coherent(std::span<RayQuery> queries, RayKind kind, RayCounts& counts) const {
  // Embree's streams take runs of a few hundred rays; invalid rays are left out of a run.
  constexpr size_t kRun = 256;
  RTCRayHit run[kRun];
  uint32_t query_of[kRun];
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (size_t begin = 0; begin < queries.size();) {
    unsigned count = 0;
    for (; begin < queries.size() && count < kRun; ++begin) {
      RayQuery& q = queries[begin];
      q.found = false;
      if (!accept(q.origin, q.dir, q.tfar, kind, false, counts)) continue;
      run[count] = embree_ray_hit(q.origin, q.dir, q.tfar);
      query_of[count++] = uint32_t(begin);
    }
    rtcIntersect1M(rtc_scene_, &context, run, count, sizeof(RTCRayHit));
    for (unsigned i = 0; i < count; ++i) {
      if (run[i].hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      RayQuery& q = queries[query_of[i]];
      q.found = true;
      complete_hit(run[i], q.hit);
    }
  }
}

bool Accel::occluded(Vec3 o, Vec3 d, float tfar, RayKind kind, RayCounts& counts) const {
  if (!accept(o, d, tfar, kind, true, counts)) return true;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = o.x; ray.org_y = o.y; ray.org_z = o.z;
  ray.dir_x = d.x; ray.dir_y = d.y; ray.dir_z = d.z;
  ray.tnear = 0.0f;
  ray.tfar = tfar;
  ray.mask = 0xffffffffu;
  ray.flags = 0;
  ray.time = 0;
  rtcOccluded1(rtc_scene_, &context, &ray);
  return ray.tfar < 0;  // Embree sets tfar to -inf on a hit
}

}  // namespace icr
