/*
 * record_compute.cpp: see record_compute.h.
 */
#include "gi/record_compute.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "accel/surface.h"
#include "core/rng.h"
#include "core/sampling.h"

namespace icr {

HemisphereLayout hemisphere_layout(int rays) {
  HemisphereLayout l;
  l.theta = std::max(2, int(std::lround(std::sqrt(double(rays) / kPi))));
  l.phi = std::max(3, int(std::lround(double(rays) / l.theta)));
  return l;
}

uint32_t record_seed(Vec3 p, uint32_t level, uint32_t render_seed) {
  uint32_t bits[3];
  std::memcpy(bits, &p, sizeof bits);
  return hash_combine(hash_combine(hash_combine(hash_combine(bits[0], bits[1]), bits[2]), level), render_seed);
}

HemisphereSamples make_hemisphere_samples(int rays) {
  HemisphereSamples s;
  s.layout = hemisphere_layout(rays);
  const size_t n = size_t(s.layout.theta) * size_t(s.layout.phi);
  s.radiance.resize(n);
  s.distance.resize(n);
  s.sin2.resize(n);
  s.phi.resize(n);
  return s;
}

namespace {

// One hemisphere ray at cosine-weighted coordinates (u, v): the radiance it brings back and its
// hit distance (+inf for a miss).
void trace_hemisphere_ray(const ShadingContext& ctx, const SurfacePoint& sp, const Frame& frame, float u, float v,
                          uint32_t level, const DeeperIndirect* deeper, Rng& rng, Vec3& radiance, float& distance,
                          RayCounts& counts) {
  radiance = Vec3(0);
  distance = std::numeric_limits<float>::infinity();
  const Vec3 dir = frame.to_world(cosine_hemisphere(u, v));
  if (dot(dir, sp.ng) <= 0) return;  // below the geometric surface: treat as blocked, no light
  Hit hit;
  if (!ctx.accel.intersect(ctx.accel.offset_origin(sp.p, sp.ng, dir), dir, 1e30f, hit, RayKind::hemisphere, counts)) {
    radiance = ctx.lights.sky();
    return;
  }
  distance = hit.t;
  const SurfacePoint h = make_surface(ctx.scene, hit, dir, Texture::Detail::coarse);
  if (max_component(h.albedo) <= 0) return;
  const LightSample ls{rng.uniform(), rng.uniform(), rng.uniform()};
  Vec3 e = ctx.lights.irradiance(h.p, h.ns, h.ng, ls, counts, deeper ? Lights::Sky::via_hemisphere : Lights::Sky::sampled);
  if (deeper) e += (*deeper)(h, level + 1);
  radiance = h.albedo * e * (1.0f / kPi);
}

float tan_theta_of(float sin2) { return std::sqrt(sin2 / std::max(1e-6f, 1 - sin2)); }

}  // namespace

void gather_hemisphere_rows(const ShadingContext& ctx, const SurfacePoint& sp, uint32_t level, uint32_t seed,
                            int row_begin, int row_end, const DeeperIndirect* deeper, HemisphereSamples& out,
                            RayCounts& counts) {
  const int M = out.layout.theta, N = out.layout.phi;
  const Frame frame(sp.ns);
  for (int j = row_begin; j < row_end; ++j) {
    Rng rng(seed, uint32_t(j), 0x4e4d);  // one stream per row: rows may run on different threads
    for (int k = 0; k < N; ++k) {
      const size_t s = size_t(j) * size_t(N) + size_t(k);
      const float u = (float(j) + rng.uniform()) / float(M);
      const float v = (float(k) + rng.uniform()) / float(N);
      out.sin2[s] = u;
      out.phi[s] = 2 * kPi * v;
      trace_hemisphere_ray(ctx, sp, frame, u, v, level, deeper, rng, out.radiance[s], out.distance[s], counts);
    }
  }
}

int refine_rays(double over_threshold) {
  if (!(over_threshold > 1)) return 0;
  return int(std::min(double(kRefineRays), std::floor(over_threshold)));
}

int refine_bright_strata(const ShadingContext& ctx, const SurfacePoint& sp, uint32_t level, uint32_t seed,
                         const DeeperIndirect* deeper, HemisphereSamples& samples, RayCounts& counts) {
  const int M = samples.layout.theta, N = samples.layout.phi;
  const size_t n = size_t(M) * size_t(N);
  std::vector<double> y(n);
  for (size_t i = 0; i < n; ++i) y[i] = double(luminance(samples.radiance[i]));
  double total = 0;  // summed apart, in a register: kept in memory beside the stores it was a chain
  for (size_t i = 0; i < n; ++i) total += y[i];
  if (!(total > 0)) return 0;
  // Strata to refine and their added rays, chosen from the first rays alone before any is added.
  std::vector<uint32_t> chosen;
  std::vector<uint8_t> added;
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < N; ++k) {
      const size_t i = size_t(j) * size_t(N) + size_t(k);
      const double others_mean = (total - y[i]) / double(n - 1);
      // The neighbours' columns wrap around in phi (a remainder per neighbour was most of this
      // loop's time).
      const size_t columns[3] = {size_t(k == 0 ? N - 1 : k - 1), size_t(k), size_t(k + 1 == N ? 0 : k + 1)};
      double brightest = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          if ((dj == 0 && dk == 0) || j + dj < 0 || j + dj >= M) continue;
          brightest = std::max(brightest, y[size_t(j + dj) * size_t(N) + columns[dk + 1]]);
        }
      // brightest / threshold > 1 only where brightest > threshold (division rounds
      // monotonically): the quotient is taken only for those, and is the same where taken.
      const double threshold = double(kBrightRatio) * others_mean;
      if (!(brightest > threshold)) continue;
      const int more = refine_rays(brightest / threshold);
      if (more > 0) {
        chosen.push_back(uint32_t(i));
        added.push_back(uint8_t(more));
      }
    }
  if (chosen.empty()) return 0;
  samples.rays.assign(n, 1);
  samples.rot_integrand.resize(n);
  const Frame frame(sp.ns);
  Rng rng(seed, 0xb417u, 0x4e4e);
  int added_rays = 0;
  for (size_t c = 0; c < chosen.size(); ++c) {
    const uint32_t i = chosen[c];
    const int j = int(i) / N, k = int(i) % N, more = added[c];
    Vec3 sum = samples.radiance[i], rot = samples.radiance[i] * tan_theta_of(samples.sin2[i]);
    double inverse_distance = std::isfinite(samples.distance[i]) ? 1.0 / samples.distance[i] : 0.0;
    for (int r = 0; r < more; ++r) {
      const float u = (float(j) + rng.uniform()) / float(M);
      const float v = (float(k) + rng.uniform()) / float(N);
      Vec3 radiance;
      float distance;
      trace_hemisphere_ray(ctx, sp, frame, u, v, level, deeper, rng, radiance, distance, counts);
      sum += radiance;
      rot += radiance * tan_theta_of(u);
      if (std::isfinite(distance)) inverse_distance += 1.0 / distance;
    }
    const float rays = float(1 + more);
    samples.rays[i] = uint8_t(1 + more);
    samples.radiance[i] = sum / rays;
    samples.rot_integrand[i] = rot / rays;
    samples.distance[i] = inverse_distance > 0 ? float(double(rays) / inverse_distance) : std::numeric_limits<float>::infinity();
    added_rays += more;
  }
  return added_rays;
}

Record record_from_samples(const HemisphereSamples& s, const Frame& frame, Vec3 position) {
  const int M = s.layout.theta, N = s.layout.phi;
  auto at = [N](int j, int k) { return size_t(j) * size_t(N) + size_t((k + N) % N); };
  Vec3 sum(0);
  double inverse_distance_sum = 0;
  Vec3 rot_local[3] = {Vec3(0), Vec3(0), Vec3(0)};
  Vec3 trans_local[3] = {Vec3(0), Vec3(0), Vec3(0)};
  for (int k = 0; k < N; ++k) {
    const float phi_k = 2 * kPi * (float(k) + 0.5f) / float(N);   // stratum centre
    const float phi_km = 2 * kPi * float(k) / float(N);           // stratum's lower boundary
    const Vec3 u_k(std::cos(phi_k), std::sin(phi_k), 0);
    const Vec3 v_k(-std::sin(phi_k), std::cos(phi_k), 0);
    const Vec3 v_km(-std::sin(phi_km), std::cos(phi_km), 0);
    Vec3 rot_sum(0), radial(0), azimuthal(0);
    Vec3 rot_c[3], radial_c[3], azimuthal_c[3];
    for (int c = 0; c < 3; ++c) rot_c[c] = radial_c[c] = azimuthal_c[c] = Vec3(0);
    for (int j = 0; j < M; ++j) {
      const size_t i = at(j, k);
      const Vec3 L = s.radiance[i];
      sum += L;
      if (std::isfinite(s.distance[i]) && s.distance[i] > 0) inverse_distance_sum += 1.0 / s.distance[i];
      const float sin2 = s.sin2[i];
      const float tan_theta = std::sqrt(sin2 / std::max(1e-6f, 1 - sin2));
      // Rotational: d(n . w)/d(angle) over cos(theta) is tan(theta) along the rotation axis.
      rot_sum += !s.rays.empty() && s.rays[i] > 1 ? s.rot_integrand[i] : L * tan_theta;
      // Translational, radial term: between strata rows j-1 and j (boundary theta_j-).
      if (j > 0) {
        const float sin_m = std::sqrt(float(j) / float(M));
        const float cos2_m = 1 - float(j) / float(M);
        const float r = std::min(s.distance[i], s.distance[at(j - 1, k)]);
        if (std::isfinite(r) && r > 0) radial += (L - s.radiance[at(j - 1, k)]) * (sin_m * cos2_m / r);
      }
      // Translational, azimuthal term: between columns k-1 and k (boundary phi_k-).
      const float sin_p = std::sqrt(float(j + 1) / float(M)), sin_m = std::sqrt(float(j) / float(M));
      const float r = std::min(s.distance[i], s.distance[at(j, k - 1)]);
      if (std::isfinite(r) && r > 0) azimuthal += (L - s.radiance[at(j, k - 1)]) * ((sin_p - sin_m) / r);
    }
    for (int c = 0; c < 3; ++c) {
      rot_local[c] += v_k * rot_sum[c];
      trans_local[c] += u_k * (radial[c] * 2 * kPi / float(N)) + v_km * azimuthal[c];
    }
  }
  Record r;
  r.position = position;
  r.normal = frame.n;
  r.irradiance = sum * (kPi / float(M * N));
  r.radius = inverse_distance_sum > 0 ? float(double(M * N) / inverse_distance_sum) : 1e30f;
  for (int c = 0; c < 3; ++c) {
    r.rot_grad[c] = frame.to_world(rot_local[c] * (kPi / float(M * N)));
    r.trans_grad[c] = frame.to_world(trans_local[c]);
  }
  return r;
}

}  // namespace icr
