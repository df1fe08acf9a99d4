/*
 * view_session.cpp: see view_session.h.
 */
#include "view/view_session.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/clock.h"
#include "core/error.h"
#include "view/camera_json.h"
#include "view/png_encode.h"

namespace icr::view {
namespace {

using json = nlohmann::json;

// The priming pass's resolution divisor (per side): a quarter (a sixteenth of the pixels, as
// icrender render's overture samples every 4th pixel of every 4th row), a half of a small image.
int priming_divisor(const CameraDesc& camera) { return camera.width >= 320 ? 4 : camera.width >= 80 ? 2 : 1; }
// The preview's: half (a quarter of the pixels) over an empty cache, where it is direct light
// alone and costs little; once the cache holds records every pixel looks them up, which at half
// the resolution takes about as long as the move's whole latency budget on 2 loaded cores, so
// then the priming pass's.
int preview_divisor(const CameraDesc& camera, bool cache_empty) {
  return cache_empty ? (camera.width >= 80 ? 2 : 1) : priming_divisor(camera);
}

// The camera at 1/d of the resolution per side.
CameraDesc reduced(CameraDesc camera, int d) {
  camera.width = std::max(1, camera.width / d);
  camera.height = std::max(1, camera.height / d);
  return camera;
}

const char* gi_name(GiMode gi) { return gi == GiMode::none ? "none" : gi == GiMode::ic ? "ic" : "path"; }

json settings_to_json(const RenderSettings& s) {
  return {{"gi", gi_name(s.gi)},
          {"bounces", s.bounces},
          {"accuracy", s.accuracy_in_use()},
          {"noise_threshold", s.noise_threshold},
          {"spp", s.samples_per_pixel()}};
}

double read_number(const json& v, const char* field, double lo, double hi) {
  if (!v.is_number()) fail(std::string("settings.") + field + ": expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi)
    fail(std::string("settings.") + field + ": must be in [" + std::to_string(lo).substr(0, 6) + ", " +
         std::to_string(hi).substr(0, 6) + "]");
  return d;
}

// Grey levels of the samples each pixel took, white at the pass's most.
std::string samples_png(int width, int height, const SampleCounts& counts, int most) {
  if (counts.size() != size_t(width) * size_t(height) || most < 1) return {};
  std::vector<uint8_t> rgb(counts.size() * 3);
  for (size_t i = 0; i < counts.size(); ++i) {
    const auto v = uint8_t(std::lround(255.0 * std::min(1.0, double(counts[i]) / double(most))));
    rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = v;
  }
  return encode_png(width, height, rgb);
}

}  // namespace

ViewSession::ViewSession(const Scene& scene, const SceneDesc& desc, const RenderOptions& options)
    : scene_(scene), desc_(desc), options_(options), camera_(desc.camera), settings_(desc.render) {
  renderer_ = std::make_unique<Renderer>(scene_, desc_, options_);
  renderer_->set_cancel(&cancel_);
  accuracy_ = settings_.accuracy_in_use();
  view_start_ = std::chrono::steady_clock::now();
}

ViewSession::~ViewSession() { stop(); }

void ViewSession::start() {
  thread_ = std::thread([this] {
    try {
      run();
    } catch (const std::exception& e) {  // e.g. the cache's memory cap: the server goes on answering
      std::lock_guard lock(mutex_);
      failure_ = one_line(e.what());
      rendering_ = false;
      std::cerr << "icrender: error: the render stopped: " << failure_ << "\n";
    }
  });
}

void ViewSession::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cancel_.store(true, std::memory_order_relaxed);  // relaxed: see the member's comment
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

CameraDesc ViewSession::camera() const {
  std::lock_guard lock(mutex_);
  return camera_;
}

void ViewSession::set_camera(const CameraDesc& camera) {
  {
    std::lock_guard lock(mutex_);
    camera_ = camera;
    camera_.width = desc_.camera.width;
    camera_.height = desc_.camera.height;
    ++view_seq_;
    view_start_ = std::chrono::steady_clock::now();
  }
  cancel_.store(true, std::memory_order_relaxed);  // relaxed: see the member's comment
  changed_.notify_all();
}

RenderSettings ViewSession::settings() const {
  std::lock_guard lock(mutex_);
  return settings_;
}

json ViewSession::apply_settings(const std::string& body) {
  const json j = parse_object(body, "settings");
  RenderSettings s = settings();
  std::string cleared;  // the fields that invalidate the cache
  for (const auto& [key, value] : j.items()) {
    if (key == "gi") {
      if (!value.is_string() || (value != "none" && value != "ic" && value != "path"))
        fail("settings.gi: expected \"none\", \"ic\" or \"path\"");
      const GiMode gi = value == "none" ? GiMode::none : value == "ic" ? GiMode::ic : GiMode::path;
      if (gi != s.gi) cleared += cleared.empty() ? "gi" : ", gi";
      s.gi = gi;
    } else if (key == "bounces") {
      if (!value.is_number_integer() || value.get<int64_t>() < 0 || value.get<int64_t>() > 16)
        fail("settings.bounces: expected an integer in [0, 16]");
      if (int(value.get<int64_t>()) != s.bounces) cleared += cleared.empty() ? "bounces" : ", bounces";
      s.bounces = int(value.get<int64_t>());
    } else if (key == "accuracy") {
      const float a = float(read_number(value, "accuracy", 1e-4, 2.0));
      if (a != s.accuracy_in_use()) cleared += cleared.empty() ? "accuracy" : ", accuracy";
      s.accuracy = a;
    } else if (key == "noise_threshold") {
      s.noise_threshold = float(read_number(value, "noise_threshold", 0.0, 1.0));
    } else {
      fail("settings: unknown field '" + one_line(key.substr(0, 40)) + "' (expected gi, bounces, accuracy, noise_threshold)");
    }
  }
  json answer;
  {
    std::lock_guard lock(mutex_);
    const bool had_cache = settings_.gi == GiMode::ic;
    settings_ = s;
    ++view_seq_;
    view_start_ = std::chrono::steady_clock::now();
    if (!cleared.empty()) {
      rebuild_ = true;
      cache_note_ = cleared + " changed: " + (had_cache ? "the cache was cleared" : "a new cache starts");
    }
    answer = {{"cache_cleared", !cleared.empty()}, {"message", cleared.empty() ? "the cache is kept" : cache_note_},
              {"settings", settings_to_json(settings_)}};
  }
  cancel_.store(true, std::memory_order_relaxed);  // relaxed: see the member's comment
  changed_.notify_all();
  return answer;
}

std::shared_ptr<const ViewImage> ViewSession::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

std::shared_ptr<const ViewImage> ViewSession::wait_image(uint64_t after, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return stopping_ || (latest_ && latest_->id > after); });
  return latest_;
}

json ViewSession::state() const {
  std::lock_guard lock(mutex_);
  json s = {{"image", latest_ ? latest_->id : 0},
            {"view", view_seq_},
            {"image_view", latest_ ? latest_->view : 0},
            {"pass", latest_ ? latest_->pass : 0},
            {"passes", kPasses},
            {"spp", latest_ ? latest_->spp : 0},
            {"render_s", latest_ ? latest_->render_s : 0.0},
            {"view_s", latest_ ? latest_->view_s : 0.0},
            {"pass_render_s", pass_seconds_},
            {"pass_sizes", pass_sizes_},
            {"pass_records", pass_records_},
            {"lookups", latest_ ? latest_->lookups : 0},
            {"records", records_},
            {"records_reused", records_at_view_},
            {"records_new", records_ - std::min(records_, records_at_view_)},
            {"views", views_},
            {"rendering", rendering_},
            {"pass_in_flight", pass_in_flight_},
            {"camera", camera_to_json(camera_)},
            {"image_camera", latest_ ? camera_to_json(latest_->camera) : json()},
            {"width", latest_ && latest_->film ? latest_->film->width : 0},
            {"height", latest_ && latest_->film ? latest_->film->height : 0},
            {"settings", settings_to_json(settings_)},
            {"cache_note", cache_note_},
            {"error", failure_},
            {"indirect", latest_ && indirect_for_ == latest_->id}};
  return s;
}

std::string ViewSession::records_json(size_t limit) const {
  std::lock_guard lock(mutex_);
  std::vector<const Record*> hits;  // camera-hit records
  for (const Record& r : records_made_)
    if (r.level == 0) hits.push_back(&r);
  const size_t count = hits.size();
  const size_t step = std::max<size_t>(1, (count + limit - 1) / std::max<size_t>(1, limit));
  json records = json::array();
  for (size_t i = 0; i < count; i += step)
    records.push_back({hits[i]->position.x, hits[i]->position.y, hits[i]->position.z, hits[i]->radius});
  return json{{"accuracy", accuracy_}, {"count", count}, {"records", records}}.dump();
}

std::vector<Record> ViewSession::records() const {
  std::lock_guard lock(mutex_);
  return records_made_;
}

ViewSession::Pass ViewSession::pass_setup(int pass, const CameraDesc& camera, const RenderSettings& settings,
                                          bool cache_empty) const {
  Pass p{camera, settings};
  p.settings.overture = false;  // the priming pass does the overture's work
  if (pass == kPreviewPass || pass == kPrimingPass) {
    const int d = pass == kPreviewPass ? preview_divisor(camera, cache_empty) : priming_divisor(camera);
    p.camera = reduced(camera, d);
    p.settings.samples_per_pixel() = 1;
    p.settings.noise_threshold = 0;
    p.settings.min_spacing_px = settings.min_spacing_px / float(d);  // the same world-space clamps
    p.settings.max_spacing_px = settings.max_spacing_px / float(d);
    p.new_records = pass != kPreviewPass;
  } else if (pass > kPasses) {
    p.settings.gi = GiMode::none;  // direct light alone: the last pass minus it is the indirect part
  }
  return p;
}

void ViewSession::run() {
  uint64_t view = 0;   // the view whose passes run
  int next_pass = 1;
  while (true) {
    Pass pass;
    int index = 0;
    bool rebuild = false;
    RenderSettings settings;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] {
        return stopping_ || view != view_seq_ || next_pass <= kPasses || (next_pass == kPasses + 1 && indirect_wanted_);
      });
      if (stopping_) break;
      if (view != view_seq_) {
        view = view_seq_;
        next_pass = 1;
        rebuild = rebuild_;
        rebuild_ = false;
        records_at_view_ = rebuild ? 0 : records_;
        pass_seconds_.clear();
        pass_sizes_.clear();
        pass_records_.clear();
        ++views_;
      }
      // Reset under the lock: a request after this point sets it again and bumps view_seq_.
      cancel_.store(false, std::memory_order_relaxed);  // relaxed: see the member's comment
      index = next_pass;
      settings = settings_;
      pass = pass_setup(index, camera_, settings_, rebuild || records_ == 0);
      rendering_ = true;
      pass_in_flight_ = index;
    }
    if (rebuild) {
      SceneDesc desc = desc_;
      desc.render = settings;
      renderer_.reset();  // the old cache's memory goes first
      renderer_ = std::make_unique<Renderer>(scene_, desc, options_);
      renderer_->set_cancel(&cancel_);
      std::lock_guard lock(mutex_);
      records_ = 0;
      records_made_.clear();
      accuracy_ = settings.accuracy_in_use();
    }
    renderer_->set_camera(pass.camera);
    renderer_->set_sampling(pass.settings);
    renderer_->set_new_records(pass.new_records);
    RenderStats stats;
    Film film = renderer_->render_frame(stats);
    if (index > kPasses) {  // the direct-only pass
      publish_indirect(film, view);
      ++next_pass;
      std::lock_guard lock(mutex_);
      rendering_ = false;
      pass_in_flight_ = 0;
      continue;
    }
    snapshot_records();
    std::unique_lock lock(mutex_);
    rendering_ = false;
    pass_in_flight_ = 0;
    if (view != view_seq_ || stopping_) continue;  // cancelled, or overtaken by a newer request
    lock.unlock();
    if (publish(pass, index, std::move(film), stats, view)) ++next_pass;
  }
}

void ViewSession::snapshot_records() {
  IrradianceCache* cache = renderer_->cache();
  std::vector<std::pair<uint32_t, Record>> by_id;
  if (cache) {
    const Octree& tree = cache->global();
    tree.for_each_record([&](uint32_t id) { by_id.emplace_back(id, tree.record(id)); });
  }
  std::sort(by_id.begin(), by_id.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Record> records;
  records.reserve(by_id.size());
  for (const auto& [id, r] : by_id) records.push_back(r);
  std::lock_guard lock(mutex_);
  records_ = records.size();
  records_made_ = std::move(records);
}

std::string ViewSession::indirect_png() {
  std::lock_guard lock(mutex_);
  if (latest_ && indirect_for_ == latest_->id) return indirect_png_;
  if (!indirect_wanted_) {
    indirect_wanted_ = true;
    changed_.notify_all();
  }
  return {};
}

void ViewSession::publish_indirect(const Film& direct, uint64_t view) {
  std::shared_ptr<const ViewImage> image = latest();
  if (!image || !image->film || image->pass != kPasses || direct.pixels.size() != image->film->pixels.size()) return;
  Film indirect(direct.width, direct.height);
  for (size_t i = 0; i < direct.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) indirect.pixels[i][c] = std::max(0.0f, image->film->pixels[i][c] - direct.pixels[i][c]);
  std::string png = encode_png(indirect.width, indirect.height, film_to_srgb8(indirect));
  std::lock_guard lock(mutex_);
  if (view != view_seq_ || latest_ != image) return;
  indirect_png_ = std::move(png);
  indirect_for_ = image->id;
  changed_.notify_all();  // the page's long poll sees "indirect" at once
}

bool ViewSession::publish(const Pass& pass, int index, Film film, const RenderStats& stats, uint64_t view) {
  auto image = std::make_shared<ViewImage>();
  image->view = view;
  image->pass = index;
  image->spp = pass.settings.samples_per_pixel();
  image->render_s = stats.render_s;
  image->lookups = stats.totals.lookups;
  image->records_created = stats.totals.records_created;
  image->camera = pass.camera;
  image->png = encode_png(film.width, film.height, film_to_srgb8(film));
  image->spp_png = samples_png(film.width, film.height, renderer_->samples_taken(), image->spp);
  image->film = std::make_shared<const Film>(std::move(film));
  {
    std::lock_guard lock(mutex_);
    if (view != view_seq_) return false;  // a request came while the image was encoded
    image->view_s = seconds_since(view_start_);
    pass_seconds_.push_back(image->render_s);
    pass_sizes_.push_back({image->film->width, image->film->height});
    pass_records_.push_back(records_);
    image->id = ++images_;
    latest_ = std::move(image);
  }
  changed_.notify_all();
  return true;
}

}  // namespace icr::view
