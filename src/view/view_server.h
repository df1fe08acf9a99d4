/*
 * view_server.h: the viewer's HTTP server (cpp-httplib) over a ViewSession. The contract
 * (README.md, "icrender view"):
 *   GET  /               the page (embedded, viewer_assets.h); GET /NAME its other files
 *   GET  /image.png      the latest image, sRGB PNG (waits up to 2 s for the first)
 *   GET  /state          JSON: pass, spp, records, records_reused, camera, render_s, ...;
 *                        ?after=ID waits up to 1 s for an image newer than ID (long poll)
 *   GET  /scene.json     the scene file with the current camera
 *   GET  /records.json   the cache's camera-hit records, [x, y, z, radius] each
 *   GET  /overlay/spp.png  samples per pixel of the latest pass
 *   GET  /overlay/indirect.png  the indirect part of the last pass (503 until rendered)
 *   POST /camera         {"eye", "look_at", "up", "fov"}, each optional: 200 or 400 with one line
 *   POST /settings       {"gi", "bounces", "accuracy", "noise_threshold"}: 200 or 400
 *   POST /save           with an output folder: writes view-NNNN.png and .exr there (names
 *                        chosen here, never by the request); 404 without one
 * Request bodies are limited to 64 KiB, reads time out after 1 s, a failing handler answers
 * 500 and the server goes on. No request names a file.
 */
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "view/scene_export.h"
#include "view/view_session.h"

namespace httplib {
class Server;
}

namespace icr::view {

struct ServerConfig {
  std::string host = "127.0.0.1";
  int port = 8080;                 // 0: any free port
  std::filesystem::path out_dir;   // empty: no saving
};

class ViewServer {
 public:
  ViewServer(ViewSession& session, const SceneExport& scene, ServerConfig config);
  ~ViewServer();
  // Binds the socket; returns the port (the chosen one for port 0). Throws InputError naming
  // --host/--port when it cannot.
  int bind();
  // Answers requests until stop() (from any thread, a signal's watcher included).
  void run();
  void stop();

 private:
  void add_routes();
  std::string save_image();

  ViewSession& session_;
  const SceneExport& scene_;
  ServerConfig config_;
  std::unique_ptr<httplib::Server> server_;
  std::mutex save_mutex_;
};

}  // namespace icr::view
