/*
 * fuzz_obj.cpp: libFuzzer target for the OBJ/MTL path (our pre-pass, tinyobjloader, material
 * and geometry validation). The input is split at the first NUL byte into an OBJ and an MTL
 * (named by "mtllib fuzz.mtl"), written to a private temporary folder and loaded.
 */
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "fuzz_support.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find('\0');
  const auto dir = icr::fuzz::work_dir("obj");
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
