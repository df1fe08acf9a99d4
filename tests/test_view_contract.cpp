/*
 * test_view_contract.cpp: the HTTP contract of `icrender view` (README.md), against the real
 * executable on the benchmark Cornell box at 150x100: the stdout line and --port 0, every
 * endpoint, good and bad cameras (400 with one line naming the field), that the image changes
 * after a move and the moved view reuses the cache's records, a settings change that clears the
 * cache, saving into --out-dir, 1,000 malformed requests after which it still answers and
 * renders, and SIGTERM stopping it within a second with no file left behind.
 */
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "support.h"
#include "view_support.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace std::chrono_literals;

namespace icr::test {
namespace {

constexpr int kPasses = 3;  // the viewer's passes (view/view_session.h): preview, priming, full

// The PNG's width and height from its IHDR chunk; {0, 0} when it is not a PNG.
std::pair<int, int> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.compare(12, 4, "IHDR") != 0) return {0, 0};
  const auto be32 = [&](size_t at) {
    return int((uint8_t(png[at]) << 24) | (uint8_t(png[at + 1]) << 16) | (uint8_t(png[at + 2]) << 8) | uint8_t(png[at + 3]));
  };
  return {be32(16), be32(20)};
}

class ViewContract : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("icr_view_contract_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "cwd");
    fs::create_directories(root_ / "out");
    const std::string scene = (source_dir() / "scenes" / "cornell.json").string();
    process_ = std::make_unique<ViewProcess>(
        ICRENDER_BIN,
        std::vector<std::string>{scene, "--port", "0", "--width", "150", "--height", "100", "--spp", "4", "--out-dir",
                                 (root_ / "out").string()},
        root_ / "cwd", root_ / "stderr.txt");
    line_ = process_->first_line(20s);
    port_ = view_port(line_);
    if (port_) client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    if (client_) client_->set_read_timeout(5, 0);
  }
  static void TearDownTestSuite() {
    client_.reset();
    process_.reset();
    fs::remove_all(root_);
  }
  void SetUp() override { ASSERT_NE(port_, 0) << "no URL line on stdout, got: '" << line_ << "'"; }

  static json state(uint64_t after = 0) {
    auto r = client_->Get(after ? "/state?after=" + std::to_string(after) : "/state");
    if (!r || r->status != 200) return json();
    return json::parse(r->body, nullptr, false);
  }
  // Waits until the latest image is pass `pass` or later of the latest request's view, whose eye
  // is `eye`, and newer than image `after` (or 20 s).
  static json wait_for(int pass, const json& eye, uint64_t after = 0) {
    const auto end = std::chrono::steady_clock::now() + 20s;
    json s = state();
    while (std::chrono::steady_clock::now() < end) {
      if (s.is_object() && s["pass"] >= pass && s["image_camera"]["eye"] == eye && s["image"] > after &&
          s["image_view"] == s["view"])
        return s;
      s = state(s.value("image", uint64_t(0)));
    }
    return s;
  }
  static std::string image() {
    auto r = client_->Get("/image.png");
    return r && r->status == 200 ? r->body : std::string();
  }

  static inline fs::path root_;
  static inline std::unique_ptr<ViewProcess> process_;
  static inline std::unique_ptr<httplib::Client> client_;
  static inline std::string line_;
  static inline int port_ = 0;
};

TEST_F(ViewContract, ServesThePageAndItsScript) {
  auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type").rfind("text/html", 0), 0u);
  EXPECT_NE(page->body.find("viewer.js"), std::string::npos);
  auto script = client_->Get("/viewer.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_NE(script->body.find("/camera"), std::string::npos);
  // No request names a file: paths outside the embedded page are unknown.
  for (const char* path : {"/../CMakeLists.txt", "/etc/passwd", "/%2e%2e/README.md", "/index.html/../x", "/scenes/cornell.json"}) {
    auto r = client_->Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
  }
}

TEST_F(ViewContract, StateAndImageOfTheFirstView) {
  const json s = wait_for(kPasses, json{278.0, 273.0, -800.0});
  ASSERT_TRUE(s.is_object());
  for (const char* key : {"pass", "spp", "records", "records_reused", "camera", "render_s"}) EXPECT_TRUE(s.contains(key)) << key;
  for (const char* key : {"eye", "look_at", "up", "fov"}) EXPECT_TRUE(s["camera"].contains(key)) << key;
  EXPECT_EQ(s["spp"], 4);
  EXPECT_GT(s["records"].get<int>(), 100);
  EXPECT_EQ(s["records_reused"], 0);
  // The preview (a quarter of the pixels, direct light and the cache's records, of which there
  // are none yet), the priming pass (half of a small image) and full resolution.
  EXPECT_EQ(s["pass_sizes"], (json{{75, 50}, {75, 50}, {150, 100}})) << s.dump();
  EXPECT_EQ(s["pass_records"][0], 0) << "the preview adds no record";
  EXPECT_GT(s["pass_records"][1].get<int>(), 0) << "the priming pass does";
  EXPECT_GT(s["render_s"].get<double>(), 0.0);
  EXPECT_EQ(s["can_save"], true);
  const std::string png = image();
  EXPECT_EQ(png_size(png), std::make_pair(150, 100));
}

TEST_F(ViewContract, SceneJsonHoldsTheCurrentCamera) {
  auto r = client_->Get("/scene.json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const json scene = json::parse(r->body, nullptr, false);
  ASSERT_TRUE(scene.is_object());
  EXPECT_EQ(scene["camera"]["eye"], state()["camera"]["eye"]);
  // Relative to the scene file's folder: the file loads when saved there, and moves with its meshes.
  const fs::path mesh = scene["meshes"][0]["file"].get<std::string>();
  EXPECT_TRUE(mesh.is_relative()) << mesh;
  EXPECT_TRUE(fs::exists(source_dir() / "scenes" / mesh)) << mesh;
}

TEST_F(ViewContract, BadCamerasAnswer400NamingTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"eye": [1, 2]})", "camera.eye"},
      {R"({"eye": [1, "a", 3]})", "camera.eye"},
      {R"({"eye": [1e999, 0, 0]})", "1e999"},
      {R"({"look_at": "there"})", "camera.look_at"},
      {R"({"look_at": [278, 273, -800]})", "camera.look_at"},  // at the eye
      {R"({"up": [0, 0, 0]})", "camera.up"},
      {R"({"up": [0, 0, 1]})", "camera.up"},                  // along the view
      {R"({"fov": 500})", "camera.fov"},
      {R"({"fov": "wide"})", "camera.fov"},
      {R"({"zoom": 2})", "zoom"},
      {R"([1, 2, 3])", "JSON object"},
      {R"({"eye": [1, 2, 3])", "malformed JSON"},
      {"", "malformed JSON"},
  };
  for (const auto& [body, field] : cases) {
    auto r = client_->Post("/camera", body, "application/json");
    ASSERT_TRUE(r) << body;
    EXPECT_EQ(r->status, 400) << body;
    EXPECT_NE(r->body.find(field), std::string::npos) << body << " -> " << r->body;
    EXPECT_EQ(r->body.find('\n'), r->body.size() - 1) << "one line: " << r->body;
  }
  EXPECT_EQ(state()["camera"]["eye"], (json{278.0, 273.0, -800.0})) << "a refused camera changes nothing";
}

TEST_F(ViewContract, AMoveChangesTheImageAndReusesRecords) {
  const json before = wait_for(kPasses, json{278.0, 273.0, -800.0});
  const std::string old_image = image();
  auto r = client_->Post("/camera", R"({"eye": [420, 300, -760]})", "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json first = wait_for(1, json{420.0, 300.0, -760.0});
  EXPECT_GE(first["pass"], 1) << first.dump();
  const json moved = wait_for(kPasses, json{420.0, 300.0, -760.0});
  ASSERT_EQ(moved["pass"], kPasses) << moved.dump();
  EXPECT_EQ(moved["records_reused"], before["records"]) << "the move started from the first view's cache";
  EXPECT_LT(moved["records_new"].get<int>(), before["records"].get<int>()) << "a small move needs fewer records than a new view";
  const std::string new_image = image();
  EXPECT_EQ(png_size(new_image), std::make_pair(150, 100));
  EXPECT_NE(new_image, old_image);
}

TEST_F(ViewContract, AMovedViewsPreviewReadsTheCacheAndAddsNothing) {
  wait_for(kPasses, state()["camera"]["eye"]);
  ASSERT_EQ(client_->Post("/camera", R"({"eye": [200, 250, -820]})", "application/json")->status, 200);
  const json s = wait_for(kPasses, json{200.0, 250.0, -820.0});
  ASSERT_EQ(s["pass_sizes"].size(), size_t(kPasses)) << s.dump();
  EXPECT_EQ(s["pass_sizes"][0], (json{75, 50})) << s.dump();
  EXPECT_GT(s["records_reused"].get<int>(), 0);
  EXPECT_EQ(s["pass_records"][0], s["records_reused"]) << "the preview only reads the cache: " << s.dump();
}

// 90 degrees in 9 steps of the eye circling the view axis (perf/viewer's circle, the
// cornell-orbit path) from an empty cache: every view starts from the records the views before
// it left, and the orbit ends with at most 1.5x the records of its first view (issue 31).
TEST_F(ViewContract, AnOrbitReusesTheRecordsOfTheViewsBefore) {
  // Two bounce changes: the second clears the cache whatever the first found.
  ASSERT_EQ(client_->Post("/settings", R"({"bounces": 2})", "application/json")->status, 200);
  ASSERT_EQ(client_->Post("/settings", R"({"bounces": 1})", "application/json")->status, 200);
  json first, previous;
  for (int k = 0; k <= 9; ++k) {
    const double a = 10.0 * k * 3.14159265358979 / 180.0;
    // Whole numbers: the state gives back exactly what was posted.
    const json eye = {278.0 + std::round(150.0 * std::cos(a)), 273.0 + std::round(150.0 * std::sin(a)), -800.0};
    const json camera = {{"eye", eye}, {"look_at", {278.0, 273.0, 280.0}}};
    ASSERT_EQ(client_->Post("/camera", camera.dump(), "application/json")->status, 200);
    const json s = wait_for(kPasses, eye);
    ASSERT_EQ(s["pass"], kPasses) << k << ": " << s.dump();
    if (k == 0) {
      EXPECT_EQ(s["records_reused"], 0) << "the cache was cleared";
      first = s;
    } else {
      EXPECT_EQ(s["records_reused"], previous["records"]) << k;
    }
    previous = s;
  }
  EXPECT_LE(previous["records"].get<double>(), 1.5 * first["records"].get<double>())
      << first["records"] << " -> " << previous["records"];
}

TEST_F(ViewContract, LatestCameraWins) {
  for (int i = 0; i < 20; ++i) {
    const std::string body = "{\"eye\": [" + std::to_string(300 + i) + ", 280, -780]}";
    ASSERT_EQ(client_->Post("/camera", body, "application/json")->status, 200);
  }
  const json s = wait_for(kPasses, json{319.0, 280.0, -780.0});
  EXPECT_EQ(s["image_camera"]["eye"], (json{319.0, 280.0, -780.0})) << s.dump();
}

TEST_F(ViewContract, SettingsThatInvalidateTheCacheClearIt) {
  auto bad = client_->Post("/settings", R"({"bounces": 99})", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(bad->body.find("settings.bounces"), std::string::npos) << bad->body;
  auto kept = client_->Post("/settings", R"({"noise_threshold": 0.1})", "application/json");
  ASSERT_TRUE(kept);
  ASSERT_EQ(kept->status, 200);
  EXPECT_EQ(json::parse(kept->body)["cache_cleared"], false);
  const json before = state();
  auto cleared = client_->Post("/settings", R"({"bounces": 2})", "application/json");
  ASSERT_TRUE(cleared);
  ASSERT_EQ(cleared->status, 200);
  const json answer = json::parse(cleared->body);
  EXPECT_EQ(answer["cache_cleared"], true);
  EXPECT_NE(answer["message"].get<std::string>().find("cache was cleared"), std::string::npos);
  const json s = wait_for(1, before["camera"]["eye"], before["image"].get<uint64_t>());
  EXPECT_EQ(s["records_reused"], 0) << s.dump();
  EXPECT_EQ(s["settings"]["bounces"], 2);
}

TEST_F(ViewContract, SavesIntoTheOutputFolderUnderItsOwnNames) {
  auto r = client_->Post("/save", "", "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_TRUE(fs::exists(root_ / "out" / "view-0001.png"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "view-0001.exr"));
}

TEST_F(ViewContract, OverlaysServeRecordsSamplesAndTheIndirectPart) {
  const json s = wait_for(kPasses, state()["camera"]["eye"]);
  auto records = client_->Get("/records.json");
  ASSERT_TRUE(records);
  const json r = json::parse(records->body, nullptr, false);
  ASSERT_TRUE(r.is_object());
  EXPECT_GT(r["count"].get<int>(), 0);
  EXPECT_LE(r["count"].get<int>(), s["records"].get<int>()) << "camera-hit records are some of the cache's";
  ASSERT_FALSE(r["records"].empty());
  EXPECT_EQ(r["records"][0].size(), 4u);
  auto spp = client_->Get("/overlay/spp.png");
  ASSERT_TRUE(spp);
  EXPECT_EQ(png_size(spp->body), std::make_pair(150, 100));
  // The indirect part is rendered once asked: 503 first, then the image.
  std::string indirect;
  for (int i = 0; i < 200 && indirect.empty(); ++i) {
    auto r2 = client_->Get("/overlay/indirect.png");
    ASSERT_TRUE(r2);
    if (r2->status == 200) indirect = r2->body;
    else std::this_thread::sleep_for(50ms);
  }
  EXPECT_EQ(png_size(indirect), std::make_pair(150, 100));
  EXPECT_NE(indirect, image()) << "the indirect part is not the image";
}

TEST_F(ViewContract, AThousandMalformedRequestsLeaveItAnsweringAndRendering) {
  const std::string huge(200 * 1024, '{');
  int refused = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto send = [&]() -> httplib::Result {
      switch (i % 8) {
        case 0: return client_->Post("/camera", "{\"eye\": [1, 2,", "application/json");
        case 1: return client_->Post("/camera", huge, "application/json");
        case 2: return client_->Post("/camera", R"({"eye": [NaN, 0, 0]})", "application/json");
        case 3: return client_->Post("/camera", R"({"fov": -1e999})", "application/json");
        case 4: return client_->Get("/no/such/path/" + std::to_string(i));
        case 5: return client_->Post("/settings", R"({"gi": 3})", "application/json");
        case 6: return client_->Delete("/camera");
        default: return client_->Get("/state?after=x" + std::string(64, '9'));
      }
    };
    const httplib::Result r = send();
    if (r && r->status >= 400) ++refused;
  }
  EXPECT_GE(refused, 870) << "every malformed request but the ?after ones is refused";
  EXPECT_TRUE(process_->running());
  auto r = client_->Post("/camera", R"({"eye": [250, 260, -820]})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const json s = wait_for(1, json{250.0, 260.0, -820.0});
  EXPECT_EQ(s["image_camera"]["eye"], (json{250.0, 260.0, -820.0})) << "still rendering";
}

TEST_F(ViewContract, SigtermStopsItWithinASecondLeavingNoFile) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(process_->stop(SIGTERM, 1000ms), 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_TRUE(fs::is_empty(root_ / "cwd"));
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(root_ / "out")) {
    ++files;
    EXPECT_EQ(entry.path().filename().string().rfind("view-0001.", 0), 0u) << entry.path();
  }
  EXPECT_EQ(files, 2u) << "the saved image, no temporary file";
}

}  // namespace
}  // namespace icr::test

namespace icr::test {
namespace {

// Refusals before it listens: one error line naming the option or file, non-zero exit.
TEST(ViewCommandLine, RefusesBadInputWithOneLineNamingIt) {
  const std::string scene = (source_dir() / "scenes" / "cornell.json").string();
  const std::pair<std::string, std::string> cases[] = {
      {"view " + scene + " --out-dir /no/such/folder", "--out-dir /no/such/folder: not a folder"},
      {"view " + scene + " --port 70000", "--port"},
      {"view " + scene + " --host 203.0.113.7 --port 0", "--host 203.0.113.7"},
      {"view /no/such/scene.json", "/no/such/scene.json"},
      {"view " + scene + " --spp 0", "--spp"},
      {"view " + scene + " -o image.png", "-o"},
  };
  for (const auto& [args, named] : cases) {
    const CliResult r = run_cli(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_EQ(r.output.rfind("icrender: error: ", 0), 0u) << args << " -> " << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << args << " -> " << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
  }
}

}  // namespace
}  // namespace icr::test
