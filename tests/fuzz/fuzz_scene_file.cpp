/*
 * fuzz_scene_file.cpp: libFuzzer target for the JSON scene-file parser. Any input must either
 * parse or throw InputError; crashes, hangs and sanitizer reports are bugs.
 */
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/assets.h"
#include "core/error.h"
#include "scene/scene_desc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const icr::AssetPaths assets({ICRENDER_SOURCE_DIR "/data"});
  try {
    icr::parse_scene_desc(std::string(reinterpret_cast<const char*>(data), size),
                          ICRENDER_SOURCE_DIR "/scenes/fuzz.json", assets);
  } catch (const icr::InputError&) {
  }
  return 0;
}
