/*
 * view_server.cpp: see view_server.h.
 */
#include "view/view_server.h"

#include <cstdio>

#include <httplib.h>

#include "core/error.h"
#include "film/image_io.h"
#include "view/camera_json.h"
#include "view/viewer_assets.h"

namespace icr::view {
namespace {

constexpr size_t kMaxBody = 64 * 1024;
constexpr size_t kMaxRecordDots = 20000;

void no_store(httplib::Response& res) { res.set_header("Cache-Control", "no-store"); }

// A one-line text answer: errors name what is wrong.
void answer_line(httplib::Response& res, int status, const std::string& line) {
  res.status = status;
  no_store(res);
  res.set_content(one_line(line) + "\n", "text/plain; charset=utf-8");
}

std::string content_type(std::string_view name) {
  if (name.ends_with(".html")) return "text/html; charset=utf-8";
  if (name.ends_with(".js")) return "text/javascript; charset=utf-8";
  if (name.ends_with(".css")) return "text/css; charset=utf-8";
  return "application/octet-stream";
}

// ?after=N as a number (0 when absent or not one).
uint64_t after_param(const httplib::Request& req) {
  if (!req.has_param("after")) return 0;
  const std::string v = req.get_param_value("after");
  if (v.empty() || v.size() > 19 || v.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::stoull(v);
}

}  // namespace

ViewServer::ViewServer(ViewSession& session, const SceneExport& scene, ServerConfig config)
    : session_(session), scene_(scene), config_(std::move(config)), server_(std::make_unique<httplib::Server>()) {
  server_->set_payload_max_length(kMaxBody);
  server_->set_read_timeout(1, 0);
  server_->set_write_timeout(2, 0);
  // One request per connection: no idle kept-alive connection holds a worker, so stop() (which
  // waits for the workers) waits at most for a connection's first request, 1 s.
  server_->set_keep_alive_max_count(1);
  server_->set_keep_alive_timeout(1);
  server_->new_task_queue = [] { return new httplib::ThreadPool(8); };
  add_routes();
}

ViewServer::~ViewServer() = default;

int ViewServer::bind() {
  const std::string where = "--host " + config_.host + " --port " + std::to_string(config_.port);
  int port = config_.port;
  if (port == 0) {
    port = server_->bind_to_any_port(config_.host);
    if (port < 0) fail(where + ": cannot listen there");
  } else if (!server_->bind_to_port(config_.host, port)) {
    fail(where + ": cannot listen there (in use, or not this machine's address)");
  }
  return port;
}

void ViewServer::run() { server_->listen_after_bind(); }

void ViewServer::stop() { server_->stop(); }

void ViewServer::add_routes() {
  httplib::Server& s = *server_;
  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    const ViewerAsset* page = find_viewer_asset("index.html");
    no_store(res);
    res.set_content(std::string(page->bytes), content_type(page->name));
  });
  s.Get(R"(/([a-z_-]+\.(js|css|html)))", [](const httplib::Request& req, httplib::Response& res) {
    const ViewerAsset* asset = find_viewer_asset(req.matches[1].str());
    if (!asset) return answer_line(res, 404, "icrender: no such page: " + req.path.substr(0, 100));
    no_store(res);
    res.set_content(std::string(asset->bytes), content_type(asset->name));
  });
  s.Get("/image.png", [this](const httplib::Request&, httplib::Response& res) {
    auto image = session_.wait_image(0, std::chrono::milliseconds(2000));
    if (!image) return answer_line(res, 503, "icrender: no image yet");
    no_store(res);
    res.set_header("X-Image-Id", std::to_string(image->id));
    res.set_content(image->png, "image/png");
  });
  s.Get("/overlay/spp.png", [this](const httplib::Request&, httplib::Response& res) {
    auto image = session_.latest();
    if (!image || image->spp_png.empty()) return answer_line(res, 503, "icrender: no image yet");
    no_store(res);
    res.set_content(image->spp_png, "image/png");
  });
  s.Get("/overlay/indirect.png", [this](const httplib::Request&, httplib::Response& res) {
    const std::string png = session_.indirect_png();
    if (png.empty()) return answer_line(res, 503, "icrender: the indirect part is being rendered after the last pass");
    no_store(res);
    res.set_content(png, "image/png");
  });
  s.Get("/state", [this](const httplib::Request& req, httplib::Response& res) {
    const uint64_t after = after_param(req);
    if (after) session_.wait_image(after, std::chrono::milliseconds(1000));
    nlohmann::json state = session_.state();
    state["can_save"] = !config_.out_dir.empty();
    no_store(res);
    res.set_content(state.dump(), "application/json");
  });
  s.Get("/scene.json", [this](const httplib::Request&, httplib::Response& res) {
    no_store(res);
    res.set_header("Content-Disposition", "attachment; filename=\"scene.json\"");
    res.set_content(scene_.with(session_.camera(), session_.settings()), "application/json");
  });
  s.Get("/records.json", [this](const httplib::Request&, httplib::Response& res) {
    no_store(res);
    res.set_content(session_.records_json(kMaxRecordDots), "application/json");
  });
  s.Post("/camera", [this](const httplib::Request& req, httplib::Response& res) {
    try {
      session_.set_camera(camera_from_json(req.body, session_.camera()));
    } catch (const InputError& e) {
      return answer_line(res, 400, e.what());
    }
    no_store(res);
    res.set_content(nlohmann::json{{"camera", camera_to_json(session_.camera())}}.dump(), "application/json");
  });
  s.Post("/settings", [this](const httplib::Request& req, httplib::Response& res) {
    nlohmann::json answer;
    try {
      answer = session_.apply_settings(req.body);
    } catch (const InputError& e) {
      return answer_line(res, 400, e.what());
    }
    no_store(res);
    res.set_content(answer.dump(), "application/json");
  });
  s.Post("/save", [this](const httplib::Request&, httplib::Response& res) {
    if (config_.out_dir.empty()) return answer_line(res, 404, "icrender: saving needs --out-dir");
    try {
      const std::string name = save_image();
      no_store(res);
      res.set_content(nlohmann::json{{"files", {name + ".png", name + ".exr"}}}.dump(), "application/json");
    } catch (const InputError& e) {
      answer_line(res, 500, e.what());
    }
  });
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string what = res.status == 404   ? "no such path: " + req.path.substr(0, 100)
                             : res.status == 413 ? "request too large (at most 64 KiB)"
                                                 : "request refused (HTTP " + std::to_string(res.status) + ")";
    res.set_content("icrender: " + one_line(what) + "\n", "text/plain; charset=utf-8");
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
    std::string what = "unexpected failure";
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    answer_line(res, 500, "icrender: error: " + what);
  });
}

std::string ViewServer::save_image() {
  std::lock_guard lock(save_mutex_);
  auto image = session_.latest();
  if (!image || !image->film) fail("no image yet");
  namespace fs = std::filesystem;
  for (int n = 1; n < 100000; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "view-%04d", n);
    std::error_code ec;
    if (fs::exists(config_.out_dir / (std::string(name) + ".png"), ec) ||
        fs::exists(config_.out_dir / (std::string(name) + ".exr"), ec))
      continue;
    write_image(config_.out_dir / (std::string(name) + ".png"), *image->film);
    write_image(config_.out_dir / (std::string(name) + ".exr"), *image->film);
    return name;
  }
  fail("--out-dir " + config_.out_dir.string() + ": no free file name");
}

}  // namespace icr::view
