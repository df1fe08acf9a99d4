/*
 * texture_loads.cpp: see texture_loads.h.
 */
#include "scene/texture_loads.h"

#include "core/clock.h"
#include "core/image_codec.h"

namespace icr {

int TextureLoads::add(Scene& scene, const std::filesystem::path& file, const std::string& referrer,
                      Texture::Values values) {
  scene.textures.emplace_back();
  // A file the built-in reader takes (a JPEG) needs no image module; for any other, start the
  // module's load now, in a thread of its own, so that it overlaps the meshes' loading.
  if (!module_ && !opens_without_module(file.string())) module_.emplace();
  Slot& slot = slots_.emplace_back();
  slot.index = int(scene.textures.size() - 1);
  arena_.execute([&] {
    tasks_.run([&slot, file, referrer, values] {
      try {
        // Waits for the image module where this file needs it and it still loads: not decoding time.
        if (!opens_without_module(file.string())) image_codec();
        const auto start = Clock::now();
        slot.texture = Texture::load(file, referrer, values);
        slot.seconds = seconds_since(start);
      } catch (...) {
        slot.error = std::current_exception();
      }
    });
  });
  return slot.index;
}

void TextureLoads::finish(Scene& scene) {
  finished_ = true;
  const auto start = Clock::now();
  arena_.execute([this] { tasks_.wait(); });
  scene.report.times.textures_wait_s += seconds_since(start);
  for (Slot& slot : slots_) {
    if (slot.error) std::rethrow_exception(slot.error);
    scene.report.times.texture_decode_s += slot.seconds;
    scene.textures[size_t(slot.index)] = std::move(slot.texture);
  }
  slots_.clear();
  if (!missing.empty()) fail_missing_textures(missing);
}

TextureLoads::~TextureLoads() {
  tasks_.cancel();
  arena_.execute([this] { tasks_.wait(); });
}

}  // namespace icr
