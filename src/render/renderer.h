/*
 * renderer.h: frames of a loaded scene: builds Embree, the lights and the cache, runs the
 * overture (optional) and the final pass of each frame inside a task_arena of the requested
 * size, and gathers statistics.
 *
 * Inputs: the Scene (geometry and materials), its SceneDesc (camera, sun and sky, render
 * settings: read once, here) and the RenderOptions: threads (>= 1, may exceed the cores),
 * the cache variant, the tile size, the cache memory cap, progress display, and whether the
 * frames are deterministic (render/deterministic_frame.h: the same pixels, records and cache
 * for any thread count and variant) or free (threads share records the moment they exist).
 */
#pragma once
#include <atomic>
#include <memory>

#include "cache/cache.h"
#include "gi/context.h"
#include "film/film.h"
#include "render/cluster.h"
#include "render/stats.h"
#include "scene/scene.h"
#include "tasks/pass_context.h"

namespace icr {

struct RenderOptions {
  int threads = 1;
  CacheVariant cache = CacheVariant::wf;
  int tile = kDefaultTile;
  size_t cache_max_bytes = kDefaultCacheBytes;
  bool progress = false;
  bool deterministic = false;
  Cluster* cluster = nullptr;  // the ranks sharing the render (render/cluster.h); null: this process alone
};

class Renderer {
 public:
  Renderer(const Scene& scene, const SceneDesc& desc, const RenderOptions& options);
  ~Renderer();
  // Renders one frame; the cache lives on between calls (animation, re-render over a full cache).
  Film render_frame(RenderStats& stats);
  // Moves the camera for the next frame (animations); the cache stays.
  void set_camera(const CameraDesc& camera);
  // The next frames' sampling (spp, noise threshold, radius clamps in pixels, overture): the
  // viewer's progressive passes. What the cache was built for (gi, bounces, accuracy, error
  // metric) must stay: a change of those needs a new Renderer.
  void set_sampling(const RenderSettings& settings) { settings_ = settings; }
  // While the flag is set, a frame skips its remaining tiles and returns what it has (the
  // viewer's camera moves); null: frames always finish.
  void set_cancel(const std::atomic<bool>* cancel) { cancel_ = cancel; }
  // false: the next frames read the cache but add no record to it; where no record is valid
  // they have no indirect light (the viewer's preview pass). Default true.
  void set_new_records(bool on) { new_records_ = on; }
  IrradianceCache* cache() { return cache_.get(); }
  const Accel& accel() const { return *accel_; }
  // While set, every ray of the renders is also logged (--record-rays; perf/raylimit).
  void set_ray_log(RayLog* log) { accel_->set_ray_log(log); }
  const Lights& lights() const { return *lights_; }
  const Camera& camera() const { return *camera_; }
  const RenderSettings& settings() const { return settings_; }
  double accel_build_seconds() const { return accel_seconds_; }
  Cluster& cluster() { return *cluster_; }
  // The camera samples each pixel of the last frame took (row-major): spp everywhere unless
  // adaptive sampling stopped some early.
  const SampleCounts& samples_taken() const { return samples_taken_; }

 private:
  Film render_frame_in_arena(RenderStats& stats);
  const Scene& scene_;
  RenderSettings settings_;
  RenderOptions options_;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Lights> lights_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<IrradianceCache> cache_;
  std::unique_ptr<Cluster> own_cluster_;  // when options.cluster is null
  Cluster* cluster_ = nullptr;
  double accel_seconds_ = 0;
  SampleCounts samples_taken_;
  const std::atomic<bool>* cancel_ = nullptr;
  bool new_records_ = true;
};

}  // namespace icr
