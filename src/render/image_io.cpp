/*
 * image_io.cpp: see image_io.h.
 */
#include "render/image_io.h"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "scene/error.h"
#include "scene/texture.h"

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
    fail("-o " + path.string() + ": unsupported image format '" + ext + "' (expected .exr, .hdr or .png)");
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fail("-o " + path.string() + ": folder " + dir.string() + " does not exist");
  if (access(dir.c_str(), W_OK) != 0) fail("-o " + path.string() + ": folder " + dir.string() + " is not writable");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    fail("-o " + path.string() + ": exists and is not a regular file");
}

void write_image(const fs::path& path, const Film& film) {
  check_output_path(path);
  const std::string ext = lower_extension(path);
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const fs::path tmp = dir / ("." + path.stem().string() + ".tmp-" + std::to_string(getpid()) + ext);
  QuietStderr quiet;  // libpng would print its own copy of any error
  auto out = OIIO::ImageOutput::create(tmp.string());
  if (!out) fail("-o " + path.string() + ": no image writer for '" + ext + "': " + OIIO::geterror());
  const bool png = ext == ".png";
  OIIO::ImageSpec spec(film.width, film.height, 3, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (ext == ".exr") spec.attribute("compression", "zip");
  std::vector<float> data(film.pixels.size() * 3);
  for (size_t i = 0; i < film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = film.pixels[i][c];
      data[3 * i + size_t(c)] = png ? linear_to_srgb(std::clamp(v, 0.0f, 1.0f)) : v;
    }
  const bool ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, data.data()) && out->close();
  if (!ok) {
    const std::string why = out->geterror();
    std::error_code ec;
    fs::remove(tmp, ec);
    fail("-o " + path.string() + ": cannot write image: " + why);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    fail("-o " + path.string() + ": cannot rename the finished image into place");
  }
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
