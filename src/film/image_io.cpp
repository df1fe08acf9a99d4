/*
 * image_io.cpp: see image_io.h.
 */
#include "film/image_io.h"

#include <memory>

#include "core/atomic_file.h"
#include "core/color.h"
#include "core/error.h"
#include "core/image_codec.h"

namespace icr {
namespace fs = std::filesystem;
namespace {

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The extension in lower case, once it is known to name a format icrender writes.
std::string image_format(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".exr" && ext != ".hdr" && ext != ".png")
    fail(path.string() + ": unsupported image format '" + ext + "' (expected .exr, .hdr or .png)");
  return ext;
}

}  // namespace

void check_output_path(const fs::path& path) {
  image_format(path);
  check_writable_file(path);
}

void write_image(const fs::path& path, const Film& film) {
  const bool png = image_format(path) == ".png";  // the folder is checked by write_file_atomically
  std::vector<float> data(film.pixels.size() * 3);
  for (size_t i = 0; i < film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = film.pixels[i][c];
      data[3 * i + size_t(c)] = png ? linear_to_srgb(std::clamp(v, 0.0f, 1.0f)) : v;
    }
  write_file_atomically(path, [&](const fs::path& temporary) {
    std::string error;
    if (!write_image_file(temporary.string(), film.width, film.height, data.data(), png, error))
      fail(path.string() + ": cannot write image: " + error);
  });
}

Film read_image(const fs::path& path) {
  std::string error;
  const std::unique_ptr<ImageReader> in = open_image_file(path.string(), error);
  if (!in) fail(path.string() + ": cannot read image: " + error);
  Film film(in->width(), in->height());
  const int channels = in->channels();
  std::vector<float> data(film.pixels.size() * size_t(channels));
  if (!in->read_rows(0, in->height(), channels, data.data()))
    fail(path.string() + ": cannot decode image: " + in->error());
  const bool encoded = in->integer_encoded();
  for (size_t i = 0; i < film.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = data[i * size_t(channels) + size_t(std::min(c, channels - 1))];
      film.pixels[i][c] = encoded ? srgb_to_linear(v) : v;
    }
  return film;
}

}  // namespace icr
