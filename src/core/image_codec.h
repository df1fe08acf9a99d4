/*
 * image_codec.h: reading and writing image files through a module loaded on first use.
 *
 * OpenImageIO brings hundreds of shared libraries whose loading and relocation take a large part
 * of a second per process. The executable therefore does not link it: the codec (src/oiio, built as the
 * module libicrender_oiio.so) is dlopen'ed the first time an image is read or written, and
 * ImageCodecPreload starts that load early, in a thread of its own (not a TBB task: the render
 * arena caps TBB's workers at the render's thread count, and a task would wait for a free
 * one), so that it overlaps the scene loading (and the render, when the caller leaves a core
 * free; otherwise the caller calls finish() before rendering). It runs at normal priority: at a low
 * priority it can starve while holding the loader's lock, and whoever needs an image then waits
 * for it. oneTBB is started before it (see the constructor): the loader's
 * lock is one for all dlopen calls. --version, --help and refusals of bad options never load
 * the module.
 *
 * The module is found as core/module.h says; a missing or broken one is an InputError naming
 * the paths tried.
 *
 * open_image_file and write_image_file take the common formats without the module: JPEG files
 * are read, EXR and PNG files written by core/builtin_codec.h (libjpeg-turbo, OpenEXR, libpng),
 * so that a render of a scene whose textures are JPEG files never loads it. Every other format
 * goes through the module.
 */
#pragma once
#include <cstddef>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include <thread>

namespace icr {

// An open image file, read in rows (so a file with too little data fails before the
// caller allocates the whole image).
class ImageReader {
 public:
  virtual ~ImageReader() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual int channels() const = 0;
  virtual int depth() const = 0;              // 1 for 2D images
  virtual bool integer_encoded() const = 0;   // 8- or 16-bit integers: sRGB-encoded by convention
  virtual bool eight_bit() const = 0;         // every channel stored as 8-bit codes
  // Rows [y0, y1) of the first `channels` channels as floats; false with error() on failure.
  virtual bool read_rows(int y0, int y1, int channels, float* out) = 0;
  // Rows [y0, y1) of channels [first, first + channels) as 8-bit codes, as stored (for
  // eight_bit() files); false with error() on failure.
  virtual bool read_rows_u8(int y0, int y1, int first, int channels, uint8_t* out) = 0;
  virtual std::string error() const = 0;
};

// The module's interface (a table of functions, versioned: a stale module is refused).
struct ImageCodec {
  static constexpr int kVersion = 2;
  int version = kVersion;
  // Null with `error` set when the file cannot be opened as an image.
  std::unique_ptr<ImageReader> (*open)(const std::string& path, std::string& error) = nullptr;
  // Writes RGB floats (`width * height * 3`), as 8-bit (sRGB-encoded by the caller) when
  // `eight_bit`, else as floats; the format follows the file name's extension.
  bool (*write_rgb)(const std::string& path, int width, int height, const float* rgb, bool eight_bit,
                    std::string& error) = nullptr;
  // The floats that read_rows gives for 8-bit codes (`n` of them): the library's own conversion,
  // so that tables built from it decode 8-bit texels to exactly what reading floats gave.
  void (*codes_to_float)(const uint8_t* codes, float* out, size_t n) = nullptr;
};

// The codec, loading the module on the first call (thread-safe; later calls are free).
const ImageCodec& image_codec();

// Whether this process has started loading the image module.
bool image_module_loaded();

// An image file opened for reading: a JPEG by the built-in reader, any other file (or a JPEG it
// leaves to the module: CMYK) through the module. Null with `error` set on failure.
std::unique_ptr<ImageReader> open_image_file(const std::string& path, std::string& error);

// Whether open_image_file takes `path` without the module (a JPEG file; false if unreadable).
bool opens_without_module(const std::string& path);

// As ImageCodec::write_rgb: .exr and .png files by the built-in writers, others by the module.
bool write_image_file(const std::string& path, int width, int height, const float* rgb, bool eight_bit,
                      std::string& error);

// Whether write_image_file writes `path` without the module (by its extension: .exr or .png).
bool writes_without_module(const std::string& path);

// The float each 8-bit code reads as: code * (1 / 255) in float, OpenImageIO's conversion
// (test_builtin_codec checks it against the module's codes_to_float for every code).
const std::array<float, 256>& code_floats();

// Starts loading the module in a thread of its own; finish() and the destructor wait for it.
class ImageCodecPreload {
 public:
  ImageCodecPreload();
  ~ImageCodecPreload();
  void finish();
  ImageCodecPreload(const ImageCodecPreload&) = delete;
  ImageCodecPreload& operator=(const ImageCodecPreload&) = delete;

 private:
  std::thread loading_;
};

}  // namespace icr

// The one symbol the module exports.
extern "C" const icr::ImageCodec* icrender_image_codec();
