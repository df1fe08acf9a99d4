/*
 * builtin_codec.cpp: see builtin_codec.h. libjpeg and libpng report fatal errors through their
 * error_exit hooks, which must not return: they longjmp back to the setjmp of the one small
 * function that called the library, which holds no object with a destructor.
 */
#include "core/builtin_codec.h"

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>
#include <jerror.h>
#include <png.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

namespace icr {
namespace {

// libjpeg's error manager, with the way back for fatal errors and the first message kept.
struct JpegErrors {
  jpeg_error_mgr mgr{};
  std::jmp_buf back{};
  char message[JMSG_LENGTH_MAX] = {};
};

void jpeg_fatal(j_common_ptr cinfo) {
  auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, errors->message);
  std::longjmp(errors->back, 1);
}

// A file cut short is an error here (libjpeg would warn and fill the rest with grey): a broken
// texture is refused, not rendered with made-up texels. Other warnings (extraneous bytes before
// a marker, common in files from cameras) are ignored, as the image is whole.
void jpeg_message(j_common_ptr cinfo, int level) {
  if (level < 0 && cinfo->err->msg_code == JWRN_JPEG_EOF) jpeg_fatal(cinfo);
}

class JpegReader final : public ImageReader {
 public:
  ~JpegReader() override {
    jpeg_destroy_decompress(&cinfo_);
    if (file_) std::fclose(file_);
  }

  // 1: ready; 0: a JPEG left to the module (CMYK or YCCK); -1: error() says why.
  int open(const std::string& path) {
    cinfo_.err = jpeg_std_error(&errors_.mgr);
    errors_.mgr.error_exit = jpeg_fatal;
    errors_.mgr.emit_message = jpeg_message;
    jpeg_create_decompress(&cinfo_);
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) {
      error_ = std::string("cannot open: ") + std::strerror(errno);
      return -1;
    }
    if (setjmp(errors_.back)) return fatal();
    jpeg_stdio_src(&cinfo_, file_);
    jpeg_read_header(&cinfo_, TRUE);
    if (cinfo_.num_components == 1) {
      cinfo_.out_color_space = JCS_GRAYSCALE;
    } else if (cinfo_.num_components == 3 &&
               (cinfo_.jpeg_color_space == JCS_YCbCr || cinfo_.jpeg_color_space == JCS_RGB)) {
      cinfo_.out_color_space = JCS_RGB;
    } else {
      return 0;
    }
    jpeg_start_decompress(&cinfo_);
    channels_ = cinfo_.output_components;
    return 1;
  }

  int width() const override { return int(cinfo_.output_width); }
  int height() const override { return int(cinfo_.output_height); }
  int channels() const override { return channels_; }
  int depth() const override { return 1; }
  bool integer_encoded() const override { return true; }
  bool eight_bit() const override { return true; }

  bool read_rows_u8(int y0, int y1, int first, int channels, uint8_t* out) override {
    if (first < 0 || channels < 1 || first + channels > channels_) {
      error_ = "channels out of range";
      return false;
    }
    const size_t stored = size_t(width()) * size_t(channels_);
    row_.resize(stored);
    for (int y = y0; y < y1; ++y) {
      if (!skip_to(y) || !next_row()) return false;
      uint8_t* dst = out + size_t(y - y0) * size_t(width()) * size_t(channels);
      if (first == 0 && channels == channels_) {
        std::memcpy(dst, row_.data(), stored);
        continue;
      }
      for (int x = 0; x < width(); ++x)
        for (int c = 0; c < channels; ++c)
          dst[size_t(x) * size_t(channels) + size_t(c)] = row_[size_t(x) * size_t(channels_) + size_t(first + c)];
    }
    return true;
  }

  bool read_rows(int y0, int y1, int channels, float* out) override {
    const int n = std::min(channels, channels_);
    std::vector<uint8_t> codes(size_t(y1 - y0) * size_t(width()) * size_t(n));
    if (!read_rows_u8(y0, y1, 0, n, codes.data())) return false;
    const auto& table = code_floats();
    const size_t texels = size_t(y1 - y0) * size_t(width());
    for (size_t i = 0; i < texels; ++i)
      for (int c = 0; c < channels; ++c)
        out[i * size_t(channels) + size_t(c)] = c < n ? table[codes[i * size_t(n) + size_t(c)]] : 0.0f;
    return true;
  }

  std::string error() const override { return error_; }

 private:
  int fatal() {
    error_ = std::string("JPEG: ") + errors_.message;
    return -1;
  }
  // Rows come in order only: an earlier row than the next one is an error.
  bool skip_to(int y) {
    if (y < int(cinfo_.output_scanline)) {
      error_ = "JPEG rows are read in order only";
      return false;
    }
    while (int(cinfo_.output_scanline) < y)
      if (!next_row()) return false;
    return true;
  }
  bool next_row() {
    if (setjmp(errors_.back)) return fatal() > 0;
    JSAMPROW rows[1] = {row_.data()};
    if (jpeg_read_scanlines(&cinfo_, rows, 1) != 1) {
      error_ = "JPEG: no more rows";
      return false;
    }
    return true;
  }

  jpeg_decompress_struct cinfo_{};
  JpegErrors errors_;
  std::FILE* file_ = nullptr;
  int channels_ = 0;
  std::vector<uint8_t> row_;
  std::string error_;
};

struct PngErrors {
  std::string message;
};

void png_fatal(png_structp png, png_const_charp message) {
  static_cast<PngErrors*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}

void png_warning_ignored(png_structp, png_const_charp) {}

// Writes the rows; false with errors.message set on a libpng error.
bool png_write_rows(std::FILE* file, int width, int height, std::vector<png_bytep>& rows, PngErrors& errors) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, png_fatal, png_warning_ignored);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    errors.message = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool is_jpeg_file(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return false;
  unsigned char magic[3] = {};
  const bool jpeg = std::fread(magic, 1, 3, file) == 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF;
  std::fclose(file);
  return jpeg;
}

std::unique_ptr<ImageReader> open_jpeg(const std::string& path, std::string& error) {
  auto reader = std::make_unique<JpegReader>();
  const int opened = reader->open(path);
  error = opened < 0 ? reader->error() : std::string();
  return opened > 0 ? std::move(reader) : nullptr;
}

bool write_exr(const std::string& path, int width, int height, const float* rgb, std::string& error) {
  try {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(rgb + c)),
                                        sizeof(float) * 3, sizeof(float) * 3 * size_t(width)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(height);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

// Rounded half away from zero from the product itself: adding 0.5 in float first would round
// v * 255 = 0.49999997 up to 1 (test_builtin_codec checks every boundary against the module).
uint8_t float_to_code(float v) { return uint8_t(std::round(std::clamp(v * 255.0f, 0.0f, 255.0f))); }

bool write_png(const std::string& path, int width, int height, const float* rgb, std::string& error) {
  std::vector<uint8_t> codes(size_t(width) * size_t(height) * 3);
  for (size_t i = 0; i < codes.size(); ++i) codes[i] = float_to_code(rgb[i]);
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) rows[size_t(y)] = codes.data() + size_t(y) * size_t(width) * 3;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    error = std::string("cannot create: ") + std::strerror(errno);
    return false;
  }
  PngErrors errors;
  const bool written = png_write_rows(file, width, height, rows, errors);
  const bool closed = std::fclose(file) == 0;
  if (!written) error = "PNG: " + errors.message;
  else if (!closed) error = std::string("cannot write: ") + std::strerror(errno);
  return written && closed;
}

}  // namespace icr
