/*
 * texture.cpp: see texture.h.
 */
#include "scene/texture.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/color.h"
#include "core/error.h"
#include "core/image_codec.h"

namespace icr {

namespace {
constexpr int kMaxTextureSide = 16384;
constexpr size_t kMaxTexels = size_t(1) << 26;  // 8192 x 8192: 768 MiB as linear RGB floats
constexpr int kStripRows = 64;

// The linear values of the 256 codes: the float each code reads as (core/image_codec.h), then
// sRGB-decoded for colour. Built once, on the first 8-bit texture.
const std::array<float, 256>& code_table(bool srgb) {
  static const auto tables = [] {
    std::array<std::array<float, 256>, 2> t;  // [0]: as stored, [1]: sRGB-decoded
    t[0] = code_floats();
    for (size_t i = 0; i < 256; ++i) t[1][i] = std::max(0.0f, srgb_to_linear(t[0][i]));
    return t;
  }();  // C++ statics: one thread builds, others wait
  return tables[srgb ? 1 : 0];
}

// Texel index i of an axis of n texels under `wrap`.
int wrapped(int i, int n, Wrap wrap) {
  switch (wrap) {
    case Wrap::repeat: return ((i % n) + n) % n;
    case Wrap::clamp: return std::clamp(i, 0, n - 1);
    case Wrap::mirror: {
      const int k = ((i % (2 * n)) + 2 * n) % (2 * n);
      return k < n ? k : 2 * n - 1 - k;
    }
  }
  return 0;
}

// A coordinate reduced to one period of its wrap mode (repeat: [0, 1), mirror: [0, 2)), so
// that far coordinates keep their fraction's digits and texel indices stay in int range.
float reduced(float c, Wrap wrap) {
  if (!std::isfinite(c)) return 0;
  switch (wrap) {
    case Wrap::repeat: return c - std::floor(c);
    case Wrap::clamp: return std::clamp(c, 0.0f, 1.0f);
    case Wrap::mirror: return c - 2 * std::floor(c / 2);
  }
  return 0;
}

}  // namespace

Texture Texture::load(const std::filesystem::path& path, const std::string& referrer, Values values) {
  const std::string name = path.string();
  std::string error;
  const std::unique_ptr<ImageReader> input = open_image_file(name, error);
  if (!input) fail(referrer + ": cannot read texture " + name + ": " + error);
  const int width = input->width(), height = input->height();
  // The header can claim anything: refuse absurd sizes before allocating for them.
  if (width <= 0 || height <= 0 || input->channels() <= 0 || input->depth() > 1 || width > kMaxTextureSide ||
      height > kMaxTextureSide || size_t(width) * size_t(height) > kMaxTexels)
    fail(referrer + ": texture " + name + " has an unusable size (" + std::to_string(width) + "x" +
         std::to_string(height) + ", " + std::to_string(input->channels()) + " channels)");
  const bool coverage = values == Values::coverage;
  const bool data = values == Values::data;  // as stored: neither sRGB-decoded nor alpha
  const bool has_alpha = input->channels() == 2 || input->channels() >= 4;
  const int channels = coverage ? (has_alpha ? std::min(input->channels(), 4) : 1) : std::min(input->channels(), 3);
  Texture tex;
  tex.full_.width = width;
  tex.full_.height = height;
  if (input->eight_bit()) {
    tex.full_.code_channels = coverage || channels < 3 ? 1 : 3;
    const int first = coverage ? channels - 1 : 0;  // coverage: the alpha channel, or the only one
    tex.full_.table = &code_table(!coverage && !data);
    const size_t row_bytes = size_t(width) * size_t(tex.full_.code_channels);
    // Pages are touched only as rows are decoded into them, so a file with too little data
    // fails having touched no more than it held.
    auto codes = std::make_shared<CodeBuffer>(row_bytes * size_t(height));
    for (int y0 = 0; y0 < height; y0 += kStripRows) {
      const int y1 = std::min(height, y0 + kStripRows);
      if (!input->read_rows_u8(y0, y1, first, tex.full_.code_channels, codes->data + size_t(y0) * row_bytes))
        fail(referrer + ": cannot decode texture " + name + ": " + input->error());
    }
    tex.full_.codes = std::move(codes);
    tex.coarse_ = tex.full_.box_filtered(kCoarseSide);
    return tex;
  }
  const bool encoded = input->integer_encoded() && !coverage && !data;
  // In strips, so a file with too little data fails before the full allocation.
  std::vector<float> raw;
  for (int y0 = 0; y0 < height; y0 += kStripRows) {
    const int y1 = std::min(height, y0 + kStripRows);
    raw.assign(size_t(y1 - y0) * size_t(width) * size_t(channels), 0.0f);
    if (!input->read_rows(y0, y1, channels, raw.data()))
      fail(referrer + ": cannot decode texture " + name + ": " + input->error());
    if (y0 == 0) tex.full_.pixels.reserve(size_t(width) * size_t(height));  // the data is there
    for (size_t i = 0; i < raw.size() / size_t(channels); ++i) {
      const float* p = &raw[i * size_t(channels)];
      Vec3 c = coverage ? Vec3(p[channels - 1]) : channels >= 3 ? Vec3(p[0], p[1], p[2]) : Vec3(p[0]);
      if (encoded) c = {srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z)};
      if (!is_finite(c)) c = Vec3(0);  // NaN or infinite texels in float images would poison the render
      tex.full_.pixels.push_back(vmax(c, Vec3(0)));
    }
  }
  tex.coarse_ = tex.full_.box_filtered(kCoarseSide);
  return tex;
}

Vec3 Texture::lookup(const TextureMap& map, float u, float v, Detail detail) const {
  const Level& level = detail == Detail::coarse ? coarse_ : full_;
  if (map.plain()) return level.bilinear(u, v);
  float s = u, t = 1 - v;  // glTF's coordinates, v down the image
  if (map.transformed) {
    const float ts = map.m00 * s + map.m01 * t + map.offset_u, tt = map.m10 * s + map.m11 * t + map.offset_v;
    s = ts;
    t = tt;
  }
  return level.bilinear(s, t, map.wrap_u, map.wrap_v);
}

Texture::Level Texture::Level::box_filtered(int max_side) const {
  const int factor_x = std::max(1, (width + max_side - 1) / max_side);
  const int factor_y = std::max(1, (height + max_side - 1) / max_side);
  Level out;
  out.width = std::max(1, width / factor_x);
  out.height = std::max(1, height / factor_y);
  out.pixels.resize(size_t(out.width) * size_t(out.height));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      Vec3 sum(0);
      int n = 0;
      for (int sy = y * factor_y; sy < std::min(height, (y + 1) * factor_y); ++sy)
        for (int sx = x * factor_x; sx < std::min(width, (x + 1) * factor_x); ++sx, ++n) sum += texel(sx, sy);
      out.pixels[size_t(y) * size_t(out.width) + size_t(x)] = sum / float(std::max(1, n));
    }
  return out;
}

Vec3 Texture::bilinear(float u, float v, Detail detail) const {
  return (detail == Detail::coarse ? coarse_ : full_).bilinear(u, v);
}

Vec3 Texture::Level::bilinear(float u, float v) const {
  const float x = (u - std::floor(u)) * float(width) - 0.5f;
  const float y = (1.0f - (v - std::floor(v))) * float(height) - 0.5f;
  return blend(x, y, Wrap::repeat, Wrap::repeat);
}

Vec3 Texture::Level::bilinear(float u, float v, Wrap wrap_u, Wrap wrap_v) const {
  return blend(reduced(u, wrap_u) * float(width) - 0.5f, reduced(v, wrap_v) * float(height) - 0.5f, wrap_u, wrap_v);
}

Vec3 Texture::Level::blend(float x, float y, Wrap wrap_u, Wrap wrap_v) const {
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  const int x0 = wrapped(int(fx), width, wrap_u), x1 = wrapped(int(fx) + 1, width, wrap_u);
  const int y0 = wrapped(int(fy), height, wrap_v), y1 = wrapped(int(fy) + 1, height, wrap_v);
  return (texel(x0, y0) * (1 - tx) + texel(x1, y0) * tx) * (1 - ty) +
         (texel(x0, y1) * (1 - tx) + texel(x1, y1) * tx) * ty;
}

}  // namespace icr
