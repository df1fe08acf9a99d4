/*
 * image_codec.cpp: see image_codec.h.
 */
#include "core/image_codec.h"

#include <algorithm>
#include <atomic>
#include <cctype>

#include <tbb/task_group.h>

#include "core/builtin_codec.h"

#include "core/error.h"
#include "core/module.h"

namespace icr {
namespace {

std::atomic<bool> module_loading{false};

std::string lower_extension(const std::string& path) {
  const size_t dot = path.find_last_of("./");
  std::string ext = dot == std::string::npos || path[dot] != '.' ? std::string() : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

const ImageCodec* load_codec(std::string& error) {
  // Relaxed: a flag for reports, read after the threads that load images have finished.
  module_loading.store(true, std::memory_order_relaxed);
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

bool image_module_loaded() { return module_loading.load(std::memory_order_relaxed); }  // see load_codec

bool opens_without_module(const std::string& path) { return is_jpeg_file(path); }

std::unique_ptr<ImageReader> open_image_file(const std::string& path, std::string& error) {
  if (opens_without_module(path)) {
    auto reader = open_jpeg(path, error);
    if (reader || !error.empty()) return reader;  // else a JPEG left to the module
  }
  return image_codec().open(path, error);
}

bool writes_without_module(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".png";
}

bool write_image_file(const std::string& path, int width, int height, const float* rgb, bool eight_bit,
                      std::string& error) {
  const std::string ext = lower_extension(path);
  if (ext == ".exr" && !eight_bit) return write_exr(path, width, height, rgb, error);
  if (ext == ".png" && eight_bit) return write_png(path, width, height, rgb, error);
  return image_codec().write_rgb(path, width, height, rgb, eight_bit, error);
}

const std::array<float, 256>& code_floats() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t;
    for (size_t i = 0; i < t.size(); ++i) t[i] = float(i) * (1.0f / 255.0f);
    return t;
  }();
  return table;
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
