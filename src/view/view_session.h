/*
 * view_session.h: the viewer's renders. One thread owns a Renderer (and so one irradiance
 * cache) and renders the current view in progressive passes:
 *   pass 1  the preview: 1 sample per pixel, direct light plus the indirect light of the records
 *           the cache already holds (none are made), at half the resolution (a quarter of the
 *           pixels) over an empty cache (the first view: direct light alone), else at the
 *           priming pass's (a moved view: mostly complete, and every pixel looks records up);
 *   pass 2  the priming pass: a quarter of the resolution (half below 320 pixels wide), 1 sample
 *           per pixel, making the records that icrender render's overture would (its radius
 *           clamps scaled so that they are the same in world space);
 *   pass 3  full resolution at the settings' samples and noise threshold (icrender render's
 *           final pass over a primed cache).
 * and, once the page asked for the indirect overlay, a direct-only pass (gi none, the cache
 * untouched) whose difference from pass 3 is the indirect part alone. Then it waits. A camera or
 * settings request cancels the pass in flight between tiles
 * (Renderer::set_cancel) and starts again at pass 1; the latest request wins. Records are world
 * space, so the cache lives on across camera moves; a change of gi, bounces or accuracy needs a
 * new cache, and the session makes one (saying so in the answer and in the state).
 *
 * Inputs: the loaded Scene (outlives the session), its SceneDesc (camera and settings after
 * the command line's overrides) and the RenderOptions (threads, variant, tile, memory cap).
 * Every method is thread-safe; the HTTP threads call them.
 */
#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/renderer.h"
#include "scene/scene.h"
#include "scene/scene_desc.h"

namespace icr::view {

// One finished pass: what GET /image.png and /state show.
struct ViewImage {
  uint64_t id = 0;              // 1, 2, ... in the order passes finished
  uint64_t view = 0;            // the camera or settings request it answers (state's "view")
  int pass = 0;                 // 1-based, of kPasses
  int spp = 0;                  // the most samples a pixel of the pass took
  double render_s = 0;          // the pass's render time
  double view_s = 0;            // from the view's request to this image
  uint64_t lookups = 0, records_created = 0;
  CameraDesc camera;
  std::shared_ptr<const Film> film;
  std::string png;              // sRGB PNG of the film
  std::string spp_png;          // samples per pixel as grey levels (white: the pass's most)
};

class ViewSession {
 public:
  static constexpr int kPreviewPass = 1, kPrimingPass = 2, kPasses = 3;
  ViewSession(const Scene& scene, const SceneDesc& desc, const RenderOptions& options);
  ~ViewSession();  // stop()
  void start();
  // Cancels the pass in flight and ends the render thread; idempotent.
  void stop();

  // The current camera; set_camera restarts the passes (the image size stays the scene's).
  CameraDesc camera() const;
  void set_camera(const CameraDesc& camera);
  // Applies {"gi", "bounces", "accuracy", "noise_threshold"} (each optional); throws
  // InputError naming the bad field. Returns {"cache_cleared": bool, "message": text}.
  nlohmann::json apply_settings(const std::string& body);
  RenderSettings settings() const;

  // The latest image (null before the first); wait_image waits up to `timeout` for one newer
  // than `after` (or the stop) and returns the latest either way.
  std::shared_ptr<const ViewImage> latest() const;
  std::shared_ptr<const ViewImage> wait_image(uint64_t after, std::chrono::milliseconds timeout) const;
  // The GET /state document.
  nlohmann::json state() const;
  // Camera-hit records of the cache after the latest pass as JSON {"accuracy": a, "records":
  // [[x, y, z, radius], ...]}, at most `limit` of them (evenly thinned).
  std::string records_json(size_t limit) const;
  // Every record of the cache after the latest pass, in the order they were made (so those a
  // view added follow those it found): perf/view_reuse classifies them.
  std::vector<Record> records() const;
  // The indirect part of the latest image (the last pass minus a direct-only pass) as an sRGB PNG, or
  // empty while it is not there yet; asking starts its pass (and those of later views).
  std::string indirect_png();

 private:
  struct Pass {
    CameraDesc camera;
    RenderSettings settings;
    bool new_records = true;  // false: the cache is only read (Renderer::set_new_records)
  };
  void run();
  // `cache_empty`: the pass starts from a cache without records.
  Pass pass_setup(int pass, const CameraDesc& camera, const RenderSettings& settings, bool cache_empty) const;
  // Makes the pass's image the latest unless a newer request came; false then.
  bool publish(const Pass& pass, int index, Film film, const RenderStats& stats, uint64_t view);
  void snapshot_records();
  void publish_indirect(const Film& direct, uint64_t view);

  const Scene& scene_;
  SceneDesc desc_;
  RenderOptions options_;
  std::unique_ptr<Renderer> renderer_;  // the render thread's, but for its first construction

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  CameraDesc camera_;
  RenderSettings settings_;
  uint64_t view_seq_ = 1;          // bumped by every camera or settings request
  bool rebuild_ = false;           // the next view needs a new cache
  std::string cache_note_;         // why the cache was last cleared
  std::string failure_;            // why the render thread ended early (empty: it did not)
  bool stopping_ = false;
  std::shared_ptr<const ViewImage> latest_;
  uint64_t images_ = 0;
  bool rendering_ = false;
  int pass_in_flight_ = 0;
  uint64_t records_ = 0, records_at_view_ = 0, views_ = 0;
  std::chrono::steady_clock::time_point view_start_;
  std::vector<Record> records_made_;  // the cache's records after the latest pass, by id
  std::vector<double> pass_seconds_;           // render_s of the current view's finished passes
  std::vector<std::array<int, 2>> pass_sizes_;  // their image sizes
  std::vector<uint64_t> pass_records_;          // the cache's records after each
  bool indirect_wanted_ = false;
  std::string indirect_png_;
  uint64_t indirect_for_ = 0;  // the image id indirect_png_ belongs to
  float accuracy_ = 0;
  // Set by a request to end the pass in flight. Relaxed everywhere: it only stops work early;
  // what the render thread then reads (the new camera) is guarded by mutex_.
  std::atomic<bool> cancel_{false};
  std::thread thread_;
};

}  // namespace icr::view
