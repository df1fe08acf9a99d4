/*
 * fuzz_gltf.cpp: libFuzzer target for the glTF reader (tinygltf's parsing, then our checks of
 * every index and byte range, the node walk, materials, lights and the camera). An input that
 * starts with "glTF" is written as fuzz.glb; any other is split at its first NUL byte into a
 * .gltf (whose buffer "fuzz.bin" is the rest) and loaded, camera first, then the scene.
 */
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "fuzz_support.h"
#include "scene/gltf.h"
#include "scene/scene.h"
#include "scene/texture_loads.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto dir = icr::fuzz::work_dir("gltf");
  std::filesystem::path file;
  if (input.rfind("glTF", 0) == 0) {
    file = dir / "fuzz.glb";
    std::ofstream(file, std::ios::binary) << input;
  } else {
    const size_t split = input.find('\0');
    file = dir / "fuzz.gltf";
    std::ofstream(file, std::ios::binary) << input.substr(0, split);
    std::ofstream(dir / "fuzz.bin", std::ios::binary) << (split == std::string::npos ? "" : input.substr(split + 1));
  }
  try {
    (void)icr::gltf_scene_desc(file, "");
  } catch (const icr::InputError&) {
  }
  icr::Scene scene;
  icr::MeshDesc mesh;
  mesh.path = file;
  try {
    icr::TextureLoads textures;
    icr::append_gltf(scene, mesh, textures.missing, textures);
    textures.finish(scene);
  } catch (const icr::InputError&) {
  }
  return 0;
}
