/*
 * image_codec.cpp: see image_codec.h.
 */
#include "core/image_codec.h"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include <tbb/task_group.h>

#include "core/error.h"

namespace icr {
namespace {
namespace fs = std::filesystem;

constexpr const char* kModuleName = "libicrender_oiio.so";

std::vector<fs::path> module_candidates() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / kModuleName);
  out.push_back(fs::path(ICRENDER_MODULE_DIR) / kModuleName);
  return out;
}

const ImageCodec* load_codec(std::string& error) {
  for (const fs::path& path : module_candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: lives as long as the process
    if (!module) {
      const char* why = dlerror();
      error = "cannot load the image module " + path.string() + ": " + (why ? why : "unknown error");
      return nullptr;
    }
    using Entry = const ImageCodec* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(module, "icrender_image_codec"));
    const ImageCodec* codec = entry ? entry() : nullptr;
    if (!codec || codec->version != ImageCodec::kVersion) {
      error = "the image module " + path.string() + " is from another icrender build";
      return nullptr;
    }
    return codec;
  }
  error = std::string("the image module ") + kModuleName + " was not found beside the executable nor in " +
          ICRENDER_MODULE_DIR;
  return nullptr;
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
  // load (about 0.45 s): have TBB load them first.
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
