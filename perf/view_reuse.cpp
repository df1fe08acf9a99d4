/*
 * view_reuse.cpp: icrender-view-reuse, what the viewer's cache does over a sequence of views
 * (perf/viewer): why a moved view adds the records it adds.
 *
 *   icrender-view-reuse SCENE.json --cameras CAMS.json [--threads 2] [--assets DIR]... --json OUT.json
 *
 * CAMS.json is a list of cameras as POST /camera takes them ({"eye": [...], "look_at": [...]},
 * each field optional). The views are rendered in order by the viewer's own session
 * (view/view_session.h: its passes, its cache, no HTTP), each until its last pass. Then every
 * record the view added is classified by whether its point was seen by an earlier view: inside
 * that view's image, on the side of the surface facing its eye (the record's normal faces the
 * ray that made it) and not hidden behind anything. Records on points no earlier view saw are
 * on newly visible surfaces; the others were made again where earlier views had looked. The
 * same test on a grid of each view's pixels (every 4th row and column) gives the share of its
 * image that shows surfaces no earlier view saw.
 *
 * OUT.json: {"views": [{"records", "added", "added_unseen", "added_seen", "pixels_unseen"}, ...],
 * "accuracy"} ("pixels_unseen": a fraction of the view's pixels that hit anything); with
 * --records also "records": [[x, y, z, nx, ny, nz, radius, view, seen before], ...].
 */
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "accel/accel.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "render/renderer.h"
#include "scene/assets.h"
#include "view/camera_json.h"
#include "view/view_session.h"
#include "tool_main.h"

namespace {
using namespace icr;
using json = nlohmann::json;

struct Options {
  std::string scene, cameras, json_out;
  bool dump_records = false;
  std::vector<std::string> assets;
  int threads = 2;
};

// Whether `camera` saw point p from the side that `normal` faces, unhidden.
bool seen_by(const CameraDesc& camera, const Accel& accel, Vec3 p, Vec3 normal) {
  const Vec3 forward = normalize(camera.look_at - camera.eye);
  const Vec3 right = normalize(cross(forward, camera.up));
  const Vec3 up = cross(right, forward);
  const Vec3 d = p - camera.eye;
  const float depth = dot(d, forward);
  if (depth <= 0 || dot(normal, d) >= 0) return false;
  const float tan_half = std::tan(camera.vfov_deg * kPi / 360.0f);
  const float aspect = float(camera.width) / float(camera.height);
  if (std::fabs(dot(d, right) / depth) > tan_half * aspect || std::fabs(dot(d, up) / depth) > tan_half) return false;
  const float distance = length(d);
  RayCounts counts;
  return !accel.occluded(camera.eye, d / distance, distance * (1.0f - 1e-4f) - 1e-3f, RayKind::primary, counts);
}

bool seen_before(const std::vector<CameraDesc>& views, size_t k, const Accel& accel, Vec3 p, Vec3 normal) {
  for (size_t j = 0; j < k; ++j)
    if (seen_by(views[j], accel, p, normal)) return true;
  return false;
}

// The share of view k's pixels (every 4th row and column) showing points no earlier view saw.
double pixels_unseen(const std::vector<CameraDesc>& views, size_t k, const Accel& accel) {
  const Camera camera(views[k]);
  size_t hits = 0, unseen = 0;
  RayCounts counts;
  for (int y = 2; y < views[k].height; y += 4)
    for (int x = 2; x < views[k].width; x += 4) {
      const Vec3 dir = camera.direction(float(x) + 0.5f, float(y) + 0.5f);
      Hit hit;
      if (!accel.intersect(views[k].eye, dir, 1e30f, hit, RayKind::primary, counts)) continue;
      ++hits;
      const Vec3 n = dot(hit.geometric_normal, dir) < 0 ? hit.geometric_normal : -hit.geometric_normal;
      const Vec3 p = hit.position + n * (1e-4f * hit.t);
      unseen += !seen_before(views, k, accel, p, n);
    }
  return hits ? double(unseen) / double(hits) : 0.0;
}

std::vector<CameraDesc> read_cameras(const std::string& file, const CameraDesc& first) {
  std::ifstream in(file);
  if (!in) fail(file + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  const json list = json::parse(text.str(), nullptr, false);
  if (!list.is_array() || list.empty()) fail(file + ": expected a list of cameras");
  std::vector<CameraDesc> views;
  CameraDesc current = first;
  for (const json& c : list) views.push_back(current = view::camera_from_json(c.dump(), current));
  return views;
}

// Renders the view until its last pass; the session's images say which view they answer.
void render_view(view::ViewSession& session, const CameraDesc& camera) {
  session.set_camera(camera);
  const uint64_t view = session.state()["view"].get<uint64_t>();
  uint64_t after = 0;
  while (true) {
    const auto image = session.wait_image(after, std::chrono::milliseconds(1000));
    const json s = session.state();
    if (!s["error"].get<std::string>().empty()) fail("the render stopped: " + s["error"].get<std::string>());
    if (image) {
      after = image->id;
      if (image->view == view && image->pass == view::ViewSession::kPasses) return;
    }
  }
}

int run(const Options& o) {
  const SceneDesc desc = load_scene_desc(o.scene, AssetPaths(o.assets));
  const Scene scene = load_scene(desc);
  const std::vector<CameraDesc> views = read_cameras(o.cameras, desc.camera);
  const Accel accel(scene);
  RenderOptions options;
  options.threads = o.threads;
  view::ViewSession session(scene, desc, options);
  session.start();
  json out = json::array(), dump = json::array();
  size_t before = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    render_view(session, views[k]);
    const std::vector<Record> records = session.records();
    size_t unseen = 0;
    for (size_t i = before; i < records.size(); ++i) {
      const Record& r = records[i];
      const bool seen = seen_before(views, k, accel, r.position, r.normal);
      unseen += !seen;
      if (o.dump_records)
        dump.push_back({r.position.x, r.position.y, r.position.z, r.normal.x, r.normal.y, r.normal.z, r.radius, k, seen});
    }
    const size_t added = records.size() - std::min(before, records.size());
    out.push_back({{"records", records.size()}, {"added", added}, {"added_unseen", unseen},
                   {"added_seen", added - unseen}, {"pixels_unseen", pixels_unseen(views, k, accel)}});
    std::fprintf(stderr, "view %zu: %zu records, %zu added (%zu on points no earlier view saw)\n", k, records.size(), added, unseen);
    before = records.size();
  }
  session.stop();
  json doc = {{"views", out}, {"accuracy", desc.render.accuracy_in_use()}};
  if (o.dump_records) doc["records"] = dump;
  const std::string text = doc.dump(2) + "\n";
  write_stream_atomically(o.json_out, [&](std::ostream& f) { f << text; });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app("icrender-view-reuse: where a sequence of viewer views adds records");
  app.add_option("scene", o.scene, "scene file")->required();
  app.add_option("--cameras", o.cameras, "JSON list of cameras, as POST /camera takes them")->required();
  app.add_option("--threads", o.threads, "threads")->check(CLI::Range(1, 1024));
  app.add_option("--assets", o.assets, "asset folders");
  app.add_option("--json", o.json_out, "output file")->required();
  app.add_flag("--records", o.dump_records, "also list the records: [x, y, z, nx, ny, nz, radius, view, seen before]");
  return icr::perf::tool_main(app, "icrender-view-reuse", argc, argv, [&] { return run(o); });
}
