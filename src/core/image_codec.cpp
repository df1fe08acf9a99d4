/*
 * image_codec.cpp: see image_codec.h.
 */
#include "core/image_codec.h"

#include <tbb/task_group.h>

#include "core/error.h"
#include "core/module.h"

namespace icr {
namespace {

const ImageCodec* load_codec(std::string& error) {
  using Entry = const ImageCodec* (*)();
  const auto entry = reinterpret_cast<Entry>(
      module_entry("libicrender_oiio.so", "icrender_image_codec", "the image module", error));
  if (!entry) return nullptr;
  const ImageCodec* codec = entry();
  if (!codec || codec->version != ImageCodec::kVersion) {
    error = "the image module libicrender_oiio.so is from another icrender build";
    return nullptr;
  }
  return codec;
}

}  // namespace

const ImageCodec& image_codec() {
  static std::string error;
  static const ImageCodec* const codec = load_codec(error);  // C++ statics: one thread loads, others wait
  if (!codec) fail(error);
  return *codec;
}

ImageCodecPreload::ImageCodecPreload() {
  // oneTBB dlopens its allocator and thread-pool server (libtbbmalloc, libirml) at first use.
  // dlopen calls run one at a time (the loader's lock), so TBB's would wait behind the module's
  // load: have TBB load them first.
  tbb::task_group warm_up;
  warm_up.run([] {});
  warm_up.wait();
  loading_ = std::thread([] {
    try {
      image_codec();
    } catch (const InputError&) {
      // Reported where an image is first needed, by the thread that needs it.
    }
  });
}

void ImageCodecPreload::finish() {
  if (loading_.joinable()) loading_.join();
}

ImageCodecPreload::~ImageCodecPreload() { finish(); }

}  // namespace icr
