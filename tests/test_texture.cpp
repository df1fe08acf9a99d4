/*
 * test_texture.cpp: Texture's bilinear lookup (scene/texture.h), on small images written to a
 * temporary folder with write_image (float EXR: linear, read back exactly; 8-bit PNG: sRGB).
 * The lookup's documented conventions: texel (x, y) of a W x H image (row 0 on top) has its
 * centre at u = (x + 1/2) / W, v = 1 - (y + 1/2) / H (v = 0 is the bottom row), wrapping repeats.
 * Texel values are small integers, so at centres, midpoints and quarter points the bilinear
 * weights (0, 1/4, 1/2) give exact results and the test compares with ==.
 *  - centres give the texel; midpoints the average of 2 or 4 texels; quarter points 3:1 mixes;
 *  - u and v wrap: u + 1 and u - 1 give the same, the edges u = 0 and v = 0 average the first
 *    and last column / row;
 *  - the coarse copy is the full image below kCoarseSide texels a side and its box filter above;
 *  - negative and non-finite texels load as 0; 8-bit images are sRGB-decoded;
 *  - 8-bit files are stored as codes (1 or 3 bytes a texel) that decode, for each of the 256
 *    codes, to exactly the float that reading the file as floats and sRGB-decoding gave (the
 *    float storage's values), for colour and coverage; 16-bit and float files keep floats: 256
 *    neighbouring 16-bit codes stay 256 distinct, increasing values.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/color.h"
#include "core/image_codec.h"
#include "film/image_io.h"
#include "scene/texture.h"
#include "support.h"

namespace icr {
namespace {

constexpr int kW = 4, kH = 2;

Vec3 value(int x, int y) { return {float(1 + x + 4 * y), float(10 * (1 + x)), float(100 * (1 + y))}; }

float u_of(float x, int w = kW) { return (x + 0.5f) / float(w); }
float v_of(float y, int h = kH) { return 1.0f - (y + 0.5f) / float(h); }

void expect_vec_eq(Vec3 got, Vec3 want, const std::string& what) {
  EXPECT_EQ(got.x, want.x) << what;
  EXPECT_EQ(got.y, want.y) << what;
  EXPECT_EQ(got.z, want.z) << what;
}

class TextureLookup : public ::testing::Test {
 protected:
  void SetUp() override {
    Film film(kW, kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) film.at(x, y) = value(x, y);
    const auto path = dir_.path() / "small.exr";
    write_image(path, film);
    texture_ = Texture::load(path, "test");
  }
  test::TempDir dir_;
  Texture texture_;
};

TEST_F(TextureLookup, SizeAsWritten) {
  EXPECT_EQ(texture_.width(), kW);
  EXPECT_EQ(texture_.height(), kH);
}

TEST_F(TextureLookup, TexelCentres) {
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      expect_vec_eq(texture_.bilinear(u_of(float(x)), v_of(float(y))), value(x, y),
                    "texel " + std::to_string(x) + ", " + std::to_string(y));
  // v = 0 is the bottom row: the image's last row (y = 1) is at v = 1/4.
  expect_vec_eq(texture_.bilinear(0.125f, 0.25f), value(0, 1), "bottom row");
  expect_vec_eq(texture_.bilinear(0.125f, 0.75f), value(0, 0), "top row");
}

TEST_F(TextureLookup, MidpointsAverage) {
  for (int x = 0; x + 1 < kW; ++x)
    for (int y = 0; y < kH; ++y)
      expect_vec_eq(texture_.bilinear(u_of(x + 0.5f), v_of(float(y))), (value(x, y) + value(x + 1, y)) * 0.5f,
                    "between columns " + std::to_string(x) + " and " + std::to_string(x + 1));
  for (int x = 0; x < kW; ++x)
    expect_vec_eq(texture_.bilinear(u_of(float(x)), 0.5f), (value(x, 0) + value(x, 1)) * 0.5f,
                  "between rows, column " + std::to_string(x));
  for (int x = 0; x + 1 < kW; ++x)
    expect_vec_eq(texture_.bilinear(u_of(x + 0.5f), 0.5f),
                  (value(x, 0) + value(x + 1, 0) + value(x, 1) + value(x + 1, 1)) * 0.25f,
                  "between four, from column " + std::to_string(x));
}

TEST_F(TextureLookup, QuarterPointsMixThreeToOne) {
  // A quarter of the way from texel (1, 0) to texel (2, 0): 3/4 of the first, 1/4 of the second.
  expect_vec_eq(texture_.bilinear(u_of(1.25f), v_of(0)), value(1, 0) * 0.75f + value(2, 0) * 0.25f, "u quarter");
  // And a quarter of the way down from row 0 to row 1.
  expect_vec_eq(texture_.bilinear(u_of(2), v_of(0.25f)), value(2, 0) * 0.75f + value(2, 1) * 0.25f, "v quarter");
}

TEST_F(TextureLookup, RepeatsInUAndV) {
  for (float du : {-2.0f, -1.0f, 1.0f, 3.0f})
    for (float dv : {-1.0f, 0.0f, 2.0f})
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
          expect_vec_eq(texture_.bilinear(u_of(float(x)) + du, v_of(float(y)) + dv), value(x, y),
                        "shifted by " + std::to_string(du) + ", " + std::to_string(dv));
}

TEST_F(TextureLookup, EdgesAverageAcrossTheWrap) {
  // u = 0 lies half a texel left of column 0's centre: halfway to column W-1 (repeat).
  for (int y = 0; y < kH; ++y) {
    const Vec3 wrap = (value(kW - 1, y) + value(0, y)) * 0.5f;
    expect_vec_eq(texture_.bilinear(0.0f, v_of(float(y))), wrap, "u = 0");
    expect_vec_eq(texture_.bilinear(1.0f, v_of(float(y))), wrap, "u = 1");
  }
  // v = 0 (bottom edge) is halfway between the bottom row and, wrapping, the top row.
  for (int x = 0; x < kW; ++x) {
    const Vec3 wrap = (value(x, 0) + value(x, 1)) * 0.5f;
    expect_vec_eq(texture_.bilinear(u_of(float(x)), 0.0f), wrap, "v = 0");
    expect_vec_eq(texture_.bilinear(u_of(float(x)), 1.0f), wrap, "v = 1");
  }
  // The corner (0, 0) mixes the four corner texels equally.
  expect_vec_eq(texture_.bilinear(0.0f, 0.0f),
                (value(0, 0) + value(kW - 1, 0) + value(0, kH - 1) + value(kW - 1, kH - 1)) * 0.25f, "corner");
}

TEST_F(TextureLookup, CoarseIsTheFullImageWhenSmall) {
  for (float u : {0.0f, 0.1f, 0.375f, 0.9f})
    for (float v : {0.0f, 0.3f, 0.75f})
      expect_vec_eq(texture_.bilinear(u, v, Texture::Detail::coarse), texture_.bilinear(u, v), "coarse = full");
}

TEST(TextureCoarse, IsTheBoxFilteredImage) {
  // 256 x 4 texels: factor 4 in x, 1 in y, so the coarse copy is 64 x 4 and coarse texel k of a
  // row averages full texels 4k .. 4k+3. Values: x + 1000 y (exact averages: quarter integers).
  constexpr int w = 256, h = 4, factor = w / Texture::kCoarseSide;
  Film film(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) film.at(x, y) = Vec3(float(x + 1000 * y), float(x % 7), 1.0f);
  test::TempDir dir;
  const auto path = dir.path() / "wide.exr";
  write_image(path, film);
  const Texture tex = Texture::load(path, "test");
  const int cw = Texture::kCoarseSide;
  for (int y = 0; y < h; ++y)
    for (int k = 0; k < cw; ++k) {
      Vec3 mean(0);
      for (int x = factor * k; x < factor * (k + 1); ++x) mean += film.at(x, y);
      mean = mean * (1.0f / factor);
      expect_vec_eq(tex.bilinear(u_of(float(k), cw), v_of(float(y), h), Texture::Detail::coarse), mean,
                    "coarse texel " + std::to_string(k) + ", " + std::to_string(y));
    }
  // The full image is still there.
  expect_vec_eq(tex.bilinear(u_of(5, w), v_of(2, h)), film.at(5, 2), "full texel");
}

TEST(TextureLoad, NegativeAndNonFiniteTexelsBecomeZero) {
  Film film(2, 1);
  film.at(0, 0) = Vec3(-1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity());
  film.at(1, 0) = Vec3(0.5f, 2.0f, 3.0f);
  test::TempDir dir;
  const auto path = dir.path() / "bad.exr";
  write_image(path, film);
  const Texture tex = Texture::load(path, "test");
  const Vec3 t0 = tex.bilinear(0.25f, 0.5f), t1 = tex.bilinear(0.75f, 0.5f);
  // A texel with any non-finite channel is dropped whole; negatives are clamped per channel.
  expect_vec_eq(t0, Vec3(0), "bad texel");
  expect_vec_eq(t1, Vec3(0.5f, 2.0f, 3.0f), "good texel");
  Film negative(1, 1);
  negative.at(0, 0) = Vec3(-2.0f, 0.25f, -0.0f);
  write_image(dir.path() / "negative.exr", negative);
  expect_vec_eq(Texture::load(dir.path() / "negative.exr", "test").bilinear(0.5f, 0.5f), Vec3(0, 0.25f, 0), "clamped");
}

TEST(TextureLoad, EightBitImagesAreSrgbDecoded) {
  // write_image stores PNGs as round(255 * linear_to_srgb(c)); the loader must return
  // srgb_to_linear(k / 255) for the stored code k. Linear values chosen as decoded codes
  // survive the round trip to the code they came from.
  const int codes[3] = {0, 128, 255};
  Film film(1, 1);
  for (int c = 0; c < 3; ++c) film.at(0, 0)[c] = srgb_to_linear(float(codes[c]) / 255.0f);
  test::TempDir dir;
  const auto path = dir.path() / "srgb.png";
  write_image(path, film);
  const Vec3 t = Texture::load(path, "test").bilinear(0.5f, 0.5f);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(t[c], srgb_to_linear(float(codes[c]) / 255.0f)) << "channel " << c;
  EXPECT_NEAR(t[1], 0.2158605f, 1e-6f);  // code 128: ((128/255 + 0.055) / 1.055)^2.4, by IEC 61966-2-1
}

// What the float storage held for each of the 256 codes of an 8-bit file: the file read as
// floats through the codec, then (colour) sRGB-decoded and clamped at 0, as texture.cpp did.
std::vector<float> float_storage_values(const std::filesystem::path& path, bool srgb) {
  std::string error;
  const auto in = image_codec().open(path.string(), error);
  EXPECT_TRUE(in) << error;
  if (!in) return {};
  std::vector<float> rgb(size_t(in->width()) * 3);
  EXPECT_TRUE(in->read_rows(0, 1, 3, rgb.data())) << in->error();
  std::vector<float> out(rgb.size());
  for (size_t i = 0; i < rgb.size(); ++i) out[i] = srgb ? std::max(0.0f, srgb_to_linear(rgb[i])) : std::max(0.0f, rgb[i]);
  return out;
}

TEST(TextureLoad, EveryEightBitCodeDecodesAsFloatStorageDid) {
  // A 256 x 1 PNG: texel k holds codes (k, 255 - k, (k * 7) % 256).
  constexpr int w = 256;
  std::vector<float> rgb(3 * w);
  std::vector<uint8_t> want_codes(3 * w);
  for (int k = 0; k < w; ++k) {
    const int codes[3] = {k, 255 - k, (k * 7) % 256};
    for (int c = 0; c < 3; ++c) {
      want_codes[size_t(3 * k + c)] = uint8_t(codes[c]);
      rgb[size_t(3 * k + c)] = float(codes[c]) / 255.0f;
    }
  }
  test::TempDir dir;
  const auto path = dir.path() / "codes.png";
  std::string error;
  ASSERT_TRUE(image_codec().write_rgb(path.string(), w, 1, rgb.data(), true, error)) << error;
  {  // The file holds exactly those codes.
    const auto in = image_codec().open(path.string(), error);
    ASSERT_TRUE(in) << error;
    ASSERT_TRUE(in->eight_bit());
    std::vector<uint8_t> codes(3 * w);
    ASSERT_TRUE(in->read_rows_u8(0, 1, 0, 3, codes.data())) << in->error();
    ASSERT_EQ(codes, want_codes);
  }
  for (const bool srgb : {true, false}) {
    const auto values = srgb ? Texture::Values::color : Texture::Values::coverage;
    const Texture tex = Texture::load(path, "test", values);
    EXPECT_EQ(tex.texel_bytes(), srgb ? 3 : 1);
    const std::vector<float> want = float_storage_values(path, srgb);
    ASSERT_EQ(want.size(), size_t(3 * w));
    std::vector<bool> seen(256, false);
    for (int k = 0; k < w; ++k) {
      const Vec3 got = tex.bilinear(u_of(float(k), w), 0.5f);
      const std::string what = std::string(srgb ? "colour" : "coverage") + " texel " + std::to_string(k);
      if (srgb) {
        expect_vec_eq(got, Vec3(want[size_t(3 * k)], want[size_t(3 * k + 1)], want[size_t(3 * k + 2)]), what);
      } else {
        expect_vec_eq(got, Vec3(want[size_t(3 * k)]), what);  // coverage: the first channel, as stored
      }
      seen[size_t(k)] = true;
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 256) << "every code is checked";
  }
}

TEST(TextureLoad, SixteenBitAndFloatFilesKeepTheirPrecision) {
  // A 16-bit PPM (maxval 65535) of 256 grey texels with neighbouring codes 30000 .. 30255: at 8
  // bits they would fall onto 2 codes; kept as floats they stay 256 distinct, increasing values.
  constexpr int w = 256, first = 30000;
  test::TempDir dir;
  const auto path = dir.path() / "deep.ppm";
  {
    std::FILE* f = std::fopen(path.string().c_str(), "wb");
    ASSERT_TRUE(f);
    std::fprintf(f, "P6\n%d 1\n65535\n", w);
    for (int k = 0; k < w; ++k)
      for (int c = 0; c < 3; ++c) {
        const int code = first + k;
        std::fputc(code >> 8, f);
        std::fputc(code & 255, f);
      }
    std::fclose(f);
  }
  const Texture tex = Texture::load(path, "test");
  EXPECT_EQ(tex.texel_bytes(), int(sizeof(Vec3)));
  float previous = -1;
  for (int k = 0; k < w; ++k) {
    const float got = tex.bilinear(u_of(float(k), w), 0.5f).x;
    const float want = srgb_to_linear(float(first + k) / 65535.0f);
    EXPECT_NEAR(got, want, 1e-6f * want) << "texel " << k;
    EXPECT_GT(got, previous) << "texel " << k << " is above texel " << k - 1;
    previous = got;
  }
  // A float file: values no 8-bit code holds come back exactly.
  Film film(2, 1);
  film.at(0, 0) = Vec3(0.1234567f, 3.5f, 1e-5f);
  film.at(1, 0) = Vec3(0.5f);
  write_image(dir.path() / "float.exr", film);
  const Texture exr = Texture::load(dir.path() / "float.exr", "test");
  EXPECT_EQ(exr.texel_bytes(), int(sizeof(Vec3)));
  expect_vec_eq(exr.bilinear(0.25f, 0.5f), film.at(0, 0), "float texel");
}

TEST(TextureLoad, MissingFileNamesThePathAndReferrer) {
  test::TempDir dir;
  try {
    Texture::load(dir.path() / "absent.png", "materials.mtl");
    FAIL() << "no exception";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("absent.png"), std::string::npos) << what;
    EXPECT_NE(what.find("materials.mtl"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace icr
