/*
 * image_io.cpp: see image_io.h.
 */
#include "film/image_io.h"

#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/color.h"
#include "core/error.h"

namespace icr {
namespace fs = std::filesystem;
namespace {

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

void check_output_path(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".exr" && ext != ".hdr" && ext != ".png")
    fail(path.string() + ": unsupported image format '" + ext + "' (expected .exr, .hdr or .png)");
  check_writable_file(path);
}

void write_image(const fs::path& path, const Film& film) {
  check_output_path(path);
  const std::string ext = lower_extension(path);
  const bool png = ext == ".png";
  std::vector<float> data(film.pixels.size() * 3);
  for (size_t i = 0; i < film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = film.pixels[i][c];
      data[3 * i + size_t(c)] = png ? linear_to_srgb(std::clamp(v, 0.0f, 1.0f)) : v;
    }
  write_file_atomically(path, [&](const fs::path& temporary) {
    QuietStderr quiet;  // libpng would print its own copy of any error
    auto out = OIIO::ImageOutput::create(temporary.string());
    if (!out) fail(path.string() + ": no image writer for '" + ext + "': " + OIIO::geterror());
    OIIO::ImageSpec spec(film.width, film.height, 3, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    if (ext == ".exr") spec.attribute("compression", "zip");
    if (!(out->open(temporary.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, data.data()) && out->close()))
      fail(path.string() + ": cannot write image: " + out->geterror());
  });
}

Film read_image(const fs::path& path) {
  QuietStderr quiet;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) fail(path.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Film film(spec.width, spec.height);
  std::vector<float> data(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    fail(path.string() + ": cannot decode image: " + in->geterror());
  const bool encoded = spec.format.basetype == OIIO::TypeDesc::UINT8;
  for (size_t i = 0; i < film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = data[i * size_t(spec.nchannels) + size_t(std::min(c, spec.nchannels - 1))];
      film.pixels[i][c] = encoded ? srgb_to_linear(v) : v;
    }
  return film;
}

}  // namespace icr
