/*
 * texture.h: an RGB texture, read once through the image codec (core/image_codec.h:
 * OpenImageIO), with bilinear lookups in linear RGB.
 * Storage follows the file: an 8-bit file keeps its 8-bit codes (1 byte a texel for one
 * channel, 3 for RGB), decoded at lookup through a table of 256 floats built from the codec's
 * own code-to-float conversion, so a texel gives exactly the float that reading it as floats
 * and sRGB-decoding it gave; 16-bit and float files are held in linear floats (16-bit ones
 * sRGB-decoded on load, float ones taken as linear). Negative channels load as 0, and a texel
 * with a non-finite channel as black.
 * A coverage texture (map_d) holds one value per texel in every channel: the image's alpha
 * where it has one (2 or 4 channels), else its first channel, as stored (not sRGB-decoded).
 * A data texture (glTF's metallicRoughnessTexture) keeps its RGB as stored (not sRGB-decoded).
 * Lookups are bilinear, each axis wrapped by repeat (the default), clamp-to-edge or mirrored
 * repeat (glTF's samplers); v = 0 is the bottom row (OBJ convention). lookup() first maps the
 * coordinates through a TextureMap's affine transform (KHR_texture_transform), given in glTF's
 * convention (v down the image) and applied there.
 * Besides the full image it keeps a box-filtered copy of at most kCoarseSide texels a side (in
 * floats) for secondary rays: a record averages hundreds of hemisphere hits, so texel detail
 * there is invisible, while random reads into a large texture cost a cache miss each.
 * Texture::load is safe to call from several threads at once (one texture each).
 */
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/large_buffer.h"
#include "core/math.h"

namespace icr {

// How texture coordinates wrap outside [0, 1] (glTF's sampler wrapS / wrapT).
enum class Wrap : uint8_t { repeat, clamp, mirror };

// How a material reads one texture: which coordinate set of its triangles (0 or 1: glTF's
// texCoord), an affine transform of them (KHR_texture_transform: (u, v) -> M (u, v) + offset in
// glTF's coordinates, M = rotation x scale) and the wrap modes.
struct TextureMap {
  uint8_t set = 0;
  Wrap wrap_u = Wrap::repeat, wrap_v = Wrap::repeat;
  bool transformed = false;
  float m00 = 1, m01 = 0, m10 = 0, m11 = 1, offset_u = 0, offset_v = 0;
  bool plain() const { return !transformed && wrap_u == Wrap::repeat && wrap_v == Wrap::repeat; }
};

class Texture {
 public:
  // Throws InputError naming `path` (and `referrer`) when the file cannot be read.
  enum class Values { color, coverage, data };
  static Texture load(const std::filesystem::path& path, const std::string& referrer, Values values = Values::color);
  enum class Detail { full, coarse };
  static constexpr int kCoarseSide = 64;

  Vec3 bilinear(float u, float v, Detail detail = Detail::full) const;
  // Through `map`'s transform and wrap modes (its set is the caller's business).
  Vec3 lookup(const TextureMap& map, float u, float v, Detail detail = Detail::full) const;
  int width() const { return full_.width; }
  int height() const { return full_.height; }
  // Bytes a texel of the full image takes: 1 or 3 for 8-bit files, 12 for float storage.
  int texel_bytes() const { return full_.codes ? full_.code_channels : int(sizeof(Vec3)); }

 private:
  // 8-bit codes in a large buffer, left uninitialised until the decoder writes them.
  struct CodeBuffer {
    size_t bytes = 0;
    uint8_t* data = nullptr;
    explicit CodeBuffer(size_t n) : bytes(n), data(static_cast<uint8_t*>(allocate_large_buffer(n))) {}
    ~CodeBuffer() { free_large_buffer(data, bytes); }
    CodeBuffer(const CodeBuffer&) = delete;
    CodeBuffer& operator=(const CodeBuffer&) = delete;
  };
  struct Level {
    int width = 0, height = 0;
    std::vector<Vec3, LargeBufferAllocator<Vec3>> pixels;  // float storage
    std::shared_ptr<const CodeBuffer> codes;                // 8-bit storage (then `pixels` is empty)
    int code_channels = 0;                                  // 1 (grey or coverage) or 3 (RGB)
    const std::array<float, 256>* table = nullptr;          // code to linear value
    Vec3 texel(int x, int y) const {
      const size_t i = size_t(y) * size_t(width) + size_t(x);
      if (!codes) return pixels[i];
      const uint8_t* c = codes->data + i * size_t(code_channels);
      const auto& t = *table;
      return code_channels == 3 ? Vec3(t[c[0]], t[c[1]], t[c[2]]) : Vec3(t[c[0]]);
    }
    Vec3 bilinear(float u, float v) const;
    Vec3 bilinear(float u, float v, Wrap wrap_u, Wrap wrap_v) const;  // u, v in the image's convention (v down)
    // The four texels around texel coordinates (x, y) (texel centres at +0.5), each axis wrapped.
    Vec3 blend(float x, float y, Wrap wrap_u, Wrap wrap_v) const;
    Level box_filtered(int max_side) const;
  };
  Level full_, coarse_;
};

}  // namespace icr
