/*
 * oiio_codec.cpp: the image module (libicrender_oiio.so): core/image_codec.h's interface
 * over OpenImageIO. The only code of icrender that links OpenImageIO; loaded with dlopen.
 */
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include "core/error.h"
#include "core/image_codec.h"

namespace icr {
namespace {

class OiioReader final : public ImageReader {
 public:
  explicit OiioReader(std::unique_ptr<OIIO::ImageInput> input) : input_(std::move(input)), spec_(input_->spec()) {}
  int width() const override { return spec_.width; }
  int height() const override { return spec_.height; }
  int channels() const override { return spec_.nchannels; }
  int depth() const override { return spec_.depth; }
  bool integer_encoded() const override {
    return spec_.format.basetype == OIIO::TypeDesc::UINT8 || spec_.format.basetype == OIIO::TypeDesc::UINT16;
  }
  bool eight_bit() const override {
    if (spec_.channelformats.empty()) return spec_.format.basetype == OIIO::TypeDesc::UINT8;
    for (const auto& f : spec_.channelformats)
      if (f.basetype != OIIO::TypeDesc::UINT8) return false;
    return true;
  }
  bool read_rows(int y0, int y1, int channels, float* out) override {
    QuietStderr quiet;  // libpng prints to stderr as well as reporting through OpenImageIO
    return input_->read_scanlines(0, 0, spec_.y + y0, spec_.y + y1, 0, 0, channels, OIIO::TypeDesc::FLOAT, out);
  }
  bool read_rows_u8(int y0, int y1, int first, int channels, uint8_t* out) override {
    QuietStderr quiet;
    return input_->read_scanlines(0, 0, spec_.y + y0, spec_.y + y1, 0, first, first + channels, OIIO::TypeDesc::UINT8,
                                  out);
  }
  std::string error() const override { return input_->geterror(); }

 private:
  std::unique_ptr<OIIO::ImageInput> input_;
  OIIO::ImageSpec spec_;
};

std::unique_ptr<ImageReader> open_image(const std::string& path, std::string& error) {
  QuietStderr quiet;
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    error = OIIO::geterror();
    return nullptr;
  }
  return std::make_unique<OiioReader>(std::move(input));
}

bool write_rgb(const std::string& path, int width, int height, const float* rgb, bool eight_bit, std::string& error) {
  QuietStderr quiet;  // libpng would print its own copy of any error
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    error = "no image writer for this file type: " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (OIIO::Strutil::iequals(OIIO::Filesystem::extension(path), ".exr")) spec.attribute("compression", "zip");
  if (out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, rgb) && out->close()) return true;
  error = out->geterror();
  return false;
}

void codes_to_float(const uint8_t* codes, float* out, size_t n) {
  OIIO::convert_pixel_values(OIIO::TypeDesc::UINT8, codes, OIIO::TypeDesc::FLOAT, out, int(n));
}

const ImageCodec kCodec = [] {
  ImageCodec c;
  c.open = open_image;
  c.write_rgb = write_rgb;
  c.codes_to_float = codes_to_float;
  return c;
}();

}  // namespace
}  // namespace icr

extern "C" const icr::ImageCodec* icrender_image_codec() { return &icr::kCodec; }
