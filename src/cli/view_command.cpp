/*
 * view_command.cpp: see view_command.h.
 *
 * SIGINT and SIGTERM are blocked in every thread from the start (the threads the session, TBB
 * and httplib start inherit the mask) and taken by one watcher thread with sigwait, which stops
 * the server; the render thread then ends after its current tile.
 */
#include "cli/view_command.h"

#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include <pthread.h>
#include <tbb/info.h>

#include "core/error.h"
#include "scene/assets.h"
#include "view/scene_export.h"
#include "view/view_server.h"
#include "view/view_session.h"

namespace icr::cli {
namespace {

// The options of `icrender render` that write files or animate: not the viewer's.
constexpr const char* kNotViewOptions[] = {"--output", "--stats", "--frames", "--orbit", "--video", "--cache-out", "--record-rays"};

RenderOptions view_render_options(const Options& o, CacheVariant variant) {
  RenderOptions options;
  options.threads = o.threads ? *o.threads : variant == CacheVariant::tra ? 1 : tbb::info::default_concurrency();
  options.threads = std::max(1, options.threads);
  options.cache = variant;
  options.tile = o.tile;
  options.cache_max_bytes = size_t(o.cache_mb) << 20;
  options.deterministic = o.deterministic && !o.free;
  return options;
}

// Blocks SIGINT and SIGTERM in this thread (and so in the threads it starts) for its lifetime.
struct BlockStopSignals {
  sigset_t set{}, old{};
  BlockStopSignals() {
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &old);
  }
  ~BlockStopSignals() { pthread_sigmask(SIG_SETMASK, &old, nullptr); }
};

std::string url_host(const std::string& host) { return host.find(':') != std::string::npos ? "[" + host + "]" : host; }

}  // namespace

void add_view_options(CLI::App& view, ViewOptions& o) {
  add_render_options(view, o.render);
  for (const char* name : kNotViewOptions) view.remove_option(view.get_option(name));
  view.add_option("--port", o.port, "TCP port (default 8080; 0: any free port)")->check(CLI::Range(0, 65535));
  view.add_option("--host", o.host, "address to listen on (default 127.0.0.1: this machine only)");
  view.add_option("--out-dir", o.out_dir, "folder where the page's save button writes images (default: no button)");
}

int run_view(const ViewOptions& vo) {
  const BlockStopSignals blocked;
  const Options& o = vo.render;
  if (!vo.out_dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(vo.out_dir, ec)) fail("--out-dir " + vo.out_dir + ": not a folder");
  }
  const CacheVariant variant = with_context("--cache:", [&] { return parse_cache_variant(o.cache); });
  SceneDesc desc = load_scene_desc(o.scene, AssetPaths(o.assets));
  apply_overrides(o, desc);
  if (variant == CacheVariant::tra && o.threads && *o.threads > 1)
    fail("--cache tra: the traditional cache is single-threaded; use --threads 1 or another variant");
  const Scene scene = load_scene(desc);
  const view::SceneExport scene_export(desc);
  view::ViewSession session(scene, desc, view_render_options(o, variant));
  view::ViewServer server(session, scene_export, {vo.host, vo.port, vo.out_dir});
  const int port = server.bind();
  if (vo.host != "127.0.0.1" && vo.host != "localhost" && vo.host != "::1")
    std::cerr << "icrender: warning: listening on " << vo.host
              << ": anyone who can reach it can drive the renderer (and, with --out-dir, fill that folder)\n";
  session.start();
  std::cout << "icrender: viewing " << o.scene << " at http://" << url_host(vo.host) << ":" << port << "/" << std::endl;

  std::atomic<bool> serving{true};
  std::thread watcher([&] {
    int signal = 0;
    sigwait(&blocked.set, &signal);
    // Relaxed: it only decides the message.
    if (serving.load(std::memory_order_relaxed) && !o.quiet)
      std::cerr << "icrender: stopping (" << (signal == SIGINT ? "SIGINT" : "SIGTERM") << ")\n";
    session.stop();  // first: it wakes the requests that wait for an image
    server.stop();
  });
  server.run();
  serving.store(false, std::memory_order_relaxed);  // relaxed: only the message depends on it
  pthread_kill(watcher.native_handle(), SIGTERM);    // blocked here: it ends the watcher's sigwait
  watcher.join();
  session.stop();
  return 0;
}

}  // namespace icr::cli
