/*
 * raylimit.cpp: icrender-raylimit, the ray-casting limit of a render's own rays. Replays a
 * ray log (icrender render ... --record-rays FILE) through Embree alone, kind by kind, in the
 * order the render cast them, at a given thread count, in two forms:
 *   single   rtcIntersect1 / rtcOccluded1 per ray, as the renderer casts them;
 *   stream   rtcIntersect1M / rtcOccluded1M over runs of up to 256 rays of one query, with
 *            a coherent context for camera and hemisphere rays (shared origins or neighbouring
 *            pixels) and an incoherent one for shadow and path rays.
 * Each form's time is the best of --repeat runs. The limit is, per kind, the faster form.
 *
 *   icrender-raylimit SCENE.json RAYS.log --json OUT.json [--threads N] [--repeat R] [--assets DIR]...
 */
#include <algorithm>
#include <chrono>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "accel/accel.h"
#include "accel/ray_log.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "tool_main.h"
#include "render/stats.h"
#include "scene/assets.h"
#include "scene/scene.h"

namespace {
using namespace icr;

constexpr size_t kChunk = 4096;  // rays per task
constexpr size_t kStream = 256;  // rays per stream call

RTCRay embree_ray(const LoggedRay& r) {
  RTCRay ray{};
  ray.org_x = r.org[0]; ray.org_y = r.org[1]; ray.org_z = r.org[2];
  ray.dir_x = r.dir[0]; ray.dir_y = r.dir[1]; ray.dir_z = r.dir[2];
  ray.tnear = 0.0f;
  ray.tfar = r.tfar;
  ray.mask = 0xffffffffu;
  return ray;
}

void cast_single(RTCScene scene, const LoggedRay* rays, size_t n) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (size_t i = 0; i < n; ++i) {
    if (rays[i].query) {
      RTCRay ray = embree_ray(rays[i]);
      rtcOccluded1(scene, &context, &ray);
    } else {
      RTCRayHit rh{};
      rh.ray = embree_ray(rays[i]);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &rh);
    }
  }
}

void cast_streams(RTCScene scene, const LoggedRay* rays, size_t n, bool coherent) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  RTCRayHit hits[kStream];
  RTCRay shadow[kStream];
  for (size_t begin = 0; begin < n;) {
    const uint8_t query = rays[begin].query;
    size_t end = begin;
    while (end < n && end - begin < kStream && rays[end].query == query) ++end;
    const unsigned count = unsigned(end - begin);
    if (query) {
      for (unsigned i = 0; i < count; ++i) shadow[i] = embree_ray(rays[begin + i]);
      rtcOccluded1M(scene, &context, shadow, count, sizeof(RTCRay));
    } else {
      for (unsigned i = 0; i < count; ++i) {
        hits[i] = RTCRayHit{};
        hits[i].ray = embree_ray(rays[begin + i]);
        hits[i].hit.geomID = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect1M(scene, &context, hits, count, sizeof(RTCRayHit));
    }
    begin = end;
  }
}

template <class Cast>
double best_seconds(const std::vector<LoggedRay>& rays, int repeat, Cast&& cast) {
  double best = 1e30;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), kChunk), [&](const tbb::blocked_range<size_t>& chunk) {
      cast(rays.data() + chunk.begin(), chunk.size());
    });
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

const char* kind_name(int kind) {
  static const char* names[] = {"primary", "shadow", "hemisphere", "path"};
  return kind < 4 ? names[kind] : "?";
}

struct Options {
  std::string scene, rays, json;
  std::vector<std::string> assets;
  int threads = 2, repeat = 3;
};

int run(const Options& o) {
  with_context("--json", [&] { check_writable_file(o.json); });
  const SceneDesc desc = load_scene_desc(o.scene, AssetPaths(o.assets));
  const Scene scene = load_scene(desc);
  const Accel accel(scene);
  const std::vector<LoggedRay> all = RayLog::read(o.rays);
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  tbb::task_arena arena(o.threads);
  nlohmann::json out = {{"scene", o.scene}, {"rays", all.size()}, {"threads", o.threads}};
  double limit_single = 0, limit_best = 0;
  for (int kind = 0; kind < int(RayKind::count); ++kind) {
    std::vector<LoggedRay> rays;
    std::copy_if(all.begin(), all.end(), std::back_inserter(rays), [&](const LoggedRay& r) { return r.kind == kind; });
    if (rays.empty()) continue;
    const bool coherent = kind == int(RayKind::primary) || kind == int(RayKind::hemisphere);
    double single = 0, stream = 0;
    arena.execute([&] {
      single = best_seconds(rays, o.repeat, [&](const LoggedRay* r, size_t n) { cast_single(accel.embree_scene(), r, n); });
      stream = best_seconds(rays, o.repeat, [&](const LoggedRay* r, size_t n) { cast_streams(accel.embree_scene(), r, n, coherent); });
    });
    limit_single += single;
    limit_best += std::min(single, stream);
    out["kinds"][kind_name(kind)] = {{"rays", rays.size()}, {"single_s", single}, {"stream_s", stream},
                                     {"single_mrays_s", 1e-6 * double(rays.size()) / single},
                                     {"stream_mrays_s", 1e-6 * double(rays.size()) / stream},
                                     {"faster", stream < single ? "stream" : "single"}};
  }
  out["limit_single_s"] = limit_single;
  out["limit_best_s"] = limit_best;
  write_stats(o.json, out);
  std::printf("%s: %zu rays, limit %.3f s single, %.3f s best form, %d threads\n", o.scene.c_str(), all.size(),
              limit_single, limit_best, o.threads);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icrender-raylimit: a render's rays through Embree alone, single and streamed"};
  Options o;
  app.add_option("scene", o.scene, "scene file (JSON) the rays were recorded in")->required();
  app.add_option("rays", o.rays, "ray log (icrender render --record-rays)")->required();
  app.add_option("--json", o.json, "results (JSON)")->required();
  app.add_option("--threads", o.threads, "threads")->check(CLI::Range(1, 4096));
  app.add_option("--repeat", o.repeat, "runs of each form; the best counts")->check(CLI::Range(1, 100));
  app.add_option("--assets", o.assets, "folder searched for meshes (repeatable)");
  return icr::perf::tool_main(app, "icrender-raylimit", argc, argv, [&] { return run(o); });
}
