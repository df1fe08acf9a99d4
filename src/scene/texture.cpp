/*
 * texture.cpp: see texture.h.
 */
#include "scene/texture.h"

#include <OpenImageIO/imageio.h>

#include "scene/error.h"

namespace icr {

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

Texture Texture::load(const std::filesystem::path& path, const std::string& referrer) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) fail(referrer + ": cannot read texture " + path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.width > 32768 || spec.height > 32768)
    fail(referrer + ": texture " + path.string() + " has unusable size");
  const int channels = spec.nchannels;
  std::vector<float> raw(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
    fail(referrer + ": cannot decode texture " + path.string() + ": " + input->geterror());
  const bool encoded = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                       spec.format.basetype == OIIO::TypeDesc::UINT16;
  Texture tex;
  tex.width_ = spec.width;
  tex.height_ = spec.height;
  tex.pixels_.resize(size_t(spec.width) * size_t(spec.height));
  for (size_t i = 0; i < tex.pixels_.size(); ++i) {
    const float* p = &raw[i * size_t(channels)];
    Vec3 c = channels >= 3 ? Vec3(p[0], p[1], p[2]) : Vec3(p[0]);
    if (encoded) c = {srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z)};
    tex.pixels_[i] = c;
  }
  return tex;
}

Vec3 Texture::bilinear(float u, float v) const {
  const float x = (u - std::floor(u)) * float(width_) - 0.5f;
  const float y = (1.0f - (v - std::floor(v))) * float(height_) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
  const int x0 = wrap(int(fx), width_), x1 = wrap(int(fx) + 1, width_);
  const int y0 = wrap(int(fy), height_), y1 = wrap(int(fy) + 1, height_);
  return (texel(x0, y0) * (1 - tx) + texel(x1, y0) * tx) * (1 - ty) +
         (texel(x0, y1) * (1 - tx) + texel(x1, y1) * tx) * ty;
}

}  // namespace icr
