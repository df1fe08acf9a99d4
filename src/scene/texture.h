/*
 * texture.h: an RGB texture held in linear floats, read once through the image codec
 * (core/image_codec.h: OpenImageIO).
 * 8- and 16-bit integer images (JPG, PNG, TIFF) are sRGB-decoded on load; float images are
 * taken as linear. Negative channels load as 0, and a texel with a non-finite channel as black.
 * A coverage texture (map_d) holds one value per texel in every channel: the image's alpha
 * where it has one (2 or 4 channels), else its first channel, as stored (not sRGB-decoded).
 * Lookups are bilinear with repeat wrapping; v = 0 is the bottom row (OBJ convention).
 * Besides the full image it keeps a box-filtered copy of at most kCoarseSide texels a side for
 * secondary rays: a record averages hundreds of hemisphere hits, so texel detail there is
 * invisible, while random reads into a large texture cost a cache miss each.
 */
#pragma once
#include <filesystem>
#include <vector>

#include "core/large_buffer.h"
#include "core/math.h"

namespace icr {

class Texture {
 public:
  // Throws InputError naming `path` (and `referrer`) when the file cannot be read.
  enum class Values { color, coverage };
  static Texture load(const std::filesystem::path& path, const std::string& referrer, Values values = Values::color);
  enum class Detail { full, coarse };
  static constexpr int kCoarseSide = 64;

  Vec3 bilinear(float u, float v, Detail detail = Detail::full) const;
  int width() const { return full_.width; }
  int height() const { return full_.height; }

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<Vec3, LargeBufferAllocator<Vec3>> pixels;
    Vec3 texel(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    Vec3 bilinear(float u, float v) const;
    Level box_filtered(int max_side) const;
  };
  Level full_, coarse_;
};


}  // namespace icr
