/*
 * fuzz_obj.cpp: libFuzzer target for the OBJ/MTL path (our pre-pass, tinyobjloader, material
 * and geometry validation). The input is split at the first NUL byte into an OBJ and an MTL
 * (named by "mtllib fuzz.mtl"), written to a private temporary folder and loaded.
 */
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "scene/scene.h"

namespace {

std::filesystem::path work_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("icrender-fuzz-obj-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find('\0');
  const auto dir = work_dir();
  std::ofstream(dir / "fuzz.obj", std::ios::binary) << input.substr(0, split);
  std::ofstream(dir / "fuzz.mtl", std::ios::binary) << (split == std::string::npos ? "" : input.substr(split + 1));
  icr::Scene scene;
  icr::MeshDesc mesh;
  mesh.path = dir / "fuzz.obj";
  try {
    icr::append_obj(scene, mesh);
  } catch (const icr::InputError&) {
  }
  return 0;
}
