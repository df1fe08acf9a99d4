/*
 * renderer.cpp: see renderer.h.
 */
#include "render/renderer.h"

#include <ctime>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "core/clock.h"
#include "core/progress.h"
#include "render/deterministic_frame.h"
#include "tasks/tile_loop.h"

namespace icr {
namespace {

// CPU seconds of all this process's threads so far: over a wall interval, how many cores were busy.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

constexpr int kOvertureStride = 4;

}  // namespace

Renderer::Renderer(const Scene& scene, const SceneDesc& desc, const RenderOptions& options)
    : scene_(scene), settings_(desc.render), options_(options) {
  if (!options.cluster) own_cluster_ = make_local_cluster();
  cluster_ = options.cluster ? options.cluster : own_cluster_.get();
  const auto start = Clock::now();
  accel_ = std::make_unique<Accel>(scene);
  accel_seconds_ = seconds_since(start);
  lights_ = std::make_unique<Lights>(scene, *accel_, desc.sun, desc.sky);
  camera_ = std::make_unique<Camera>(desc.camera);
  if (settings_.gi == GiMode::ic) {
    CacheConfig config;
    const Vec3 pad = scene.bounds.extent() * 0.01f + Vec3(1e-4f);
    config.lo = scene.bounds.lo - pad;
    config.hi = scene.bounds.hi + pad;
    config.accuracy = settings_.accuracy_in_use();
    config.max_bytes = options.cache_max_bytes;
    config.threads = options.threads;
    cache_ = make_cache(options.cache, config);
  }
}

Renderer::~Renderer() = default;

void Renderer::set_camera(const CameraDesc& camera) { camera_ = std::make_unique<Camera>(camera); }

Film Renderer::render_frame(RenderStats& stats) {
  // The frame runs in an arena of exactly the requested size; global_control lifts TBB's
  // default cap (the core count) so that more threads than cores really run.
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(options_.threads));
  tbb::task_arena arena(options_.threads);
  Film film;
  const double cpu_start = process_cpu_seconds();
  arena.execute([&] { film = render_frame_in_arena(stats); });
  stats.render_cpu_s += process_cpu_seconds() - cpu_start;
  return film;
}

Film Renderer::render_frame_in_arena(RenderStats& stats) {
  const RenderSettings& settings = settings_;
  Film film(camera_->width(), camera_->height());
  tbb::enumerable_thread_specific<ThreadStats> thread_stats;
  Progress progress(options_.progress, "render");
  PassContext final_pass{ShadingContext{scene_, *accel_, *lights_, *camera_, settings}, cache_.get(), &film, 1,
                          options_.tile, &thread_stats, &progress};
  samples_taken_.assign(film.pixels.size(), 0);
  final_pass.samples_taken = &samples_taken_;
  final_pass.cancel = cancel_;
  final_pass.new_records = new_records_;

  const bool overture = cache_ && settings.overture && settings.bounces > 0;
  const auto start = Clock::now();
  double overture_seconds = 0;
  // Ranks share a frame through the deterministic passes, which also work without a cache.
  const bool in_passes = cluster_->size() > 1 || (cache_ && options_.deterministic);
  if (in_passes) {
    const auto strides = overture ? deterministic_overture_strides(options_.tile) : std::vector<int>();
    overture_seconds = render_deterministic_frame(final_pass, strides, *cluster_);
  } else {
    if (overture) {
      run_pass(final_pass.overture(kOvertureStride));
      overture_seconds = seconds_since(start);
    }
    run_pass(final_pass);
  }
  if (cache_) cache_->end_frame();
  stats.overture_s += overture_seconds;
  stats.render_s += seconds_since(start);

  for (const ThreadStats& t : thread_stats) stats.totals += t;
  stats.accel_s = accel_seconds_;
  stats.threads = options_.threads;
  // Without a cache nothing a thread computes reaches another pixel: deterministic either way.
  stats.deterministic = in_passes || !cache_;
  stats.has_cache = cache_ != nullptr;
  stats.variant = cache_ ? variant_name(cache_->variant()) : "none";
  if (cache_) stats.cache = cache_->stats();
  stats.triangles = scene_.triangle_count();
  stats.materials = scene_.mesh_material_count;
  stats.lights = lights_->light_count();
  stats.emitter_triangles = lights_->emitter_triangles();
  stats.degenerate_skipped = scene_.report.degenerate_skipped;
  stats.width = camera_->width();
  stats.height = camera_->height();
  stats.settings = settings;
  stats.frames = 1;
  return film;
}

}  // namespace icr
