/*
 * test_builtin_codec.cpp: the image formats read and written without the image module
 * (core/builtin_codec.h) against the module (OpenImageIO), which this test loads:
 *  - the float of each of the 256 codes (code_floats) is the module's codes_to_float's;
 *  - JPEG files (RGB 4:2:0, 4:2:2 and 4:4:4, progressive, grey, odd sizes, written here with
 *    libjpeg) and every JPEG texture of the shared scenes (where ../shared/scenes exists) decode
 *    to the module's codes, byte for byte, and to its floats;
 *  - a JPEG cut short is refused with one line naming the file, by Texture::load;
 *  - EXR files written read back through the module as the floats written; PNG files hold the
 *    codes the module's own PNG writer gives, at every rounding boundary;
 *  - a render of a scene with a JPEG texture to .exr never loads the module (--stats'
 *    image_module) and gives the same texels as the module read; to .hdr it does.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include <jpeglib.h>

#include "core/builtin_codec.h"
#include "core/error.h"
#include "core/image_codec.h"
#include "film/image_io.h"
#include "scene/texture.h"
#include "support.h"

namespace icr {
namespace {
namespace fs = std::filesystem;

struct JpegKind {
  const char* name;
  int components;
  int h_sampling;  // of the first component (luma), 2 x 2 for 4:2:0
  int v_sampling;
  bool progressive;
};

// Writes a width x height JPEG of smooth gradients and noise with libjpeg.
void write_test_jpeg(const fs::path& path, int width, int height, const JpegKind& kind) {
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr jerr{};
  cinfo.err = jpeg_std_error(&jerr);
  jpeg_create_compress(&cinfo);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(file);
  jpeg_stdio_dest(&cinfo, file);
  cinfo.image_width = JDIMENSION(width);
  cinfo.image_height = JDIMENSION(height);
  cinfo.input_components = kind.components;
  cinfo.in_color_space = kind.components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 90, TRUE);
  cinfo.comp_info[0].h_samp_factor = kind.h_sampling;
  cinfo.comp_info[0].v_samp_factor = kind.v_sampling;
  if (kind.progressive) jpeg_simple_progression(&cinfo);
  jpeg_start_compress(&cinfo, TRUE);
  std::vector<uint8_t> row(size_t(width) * size_t(kind.components));
  uint32_t noise = 12345;
  for (int y = 0; y < height; ++y) {
    for (size_t i = 0; i < row.size(); ++i) {
      noise = noise * 1664525u + 1013904223u;
      row[i] = uint8_t((int(i) * 255 / int(row.size()) + y * 3 + int(noise >> 28)) & 0xFF);
    }
    JSAMPROW rows[1] = {row.data()};
    jpeg_write_scanlines(&cinfo, rows, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::fclose(file);
}

// The file's codes through the module and through the built-in reader: equal, byte for byte.
void expect_same_codes(const fs::path& path) {
  SCOPED_TRACE(path.string());
  std::string error;
  const auto module = image_codec().open(path.string(), error);
  ASSERT_TRUE(module) << error;
  ASSERT_TRUE(is_jpeg_file(path.string()));
  const auto builtin = open_jpeg(path.string(), error);
  ASSERT_TRUE(builtin) << error;
  ASSERT_EQ(builtin->width(), module->width());
  ASSERT_EQ(builtin->height(), module->height());
  ASSERT_EQ(builtin->channels(), module->channels());
  ASSERT_TRUE(module->eight_bit());
  EXPECT_TRUE(builtin->eight_bit());
  EXPECT_TRUE(builtin->integer_encoded());
  const int c = module->channels();
  const size_t n = size_t(module->width()) * size_t(module->height()) * size_t(c);
  std::vector<uint8_t> want(n), got(n);
  ASSERT_TRUE(module->read_rows_u8(0, module->height(), 0, c, want.data())) << module->error();
  ASSERT_TRUE(builtin->read_rows_u8(0, builtin->height(), 0, c, got.data())) << builtin->error();
  size_t differing = 0;
  for (size_t i = 0; i < n; ++i) differing += want[i] != got[i];
  EXPECT_EQ(differing, 0u) << "of " << n << " codes";
}

TEST(BuiltinCodec, CodeFloatsAreTheModules) {
  std::array<uint8_t, 256> codes;
  for (int i = 0; i < 256; ++i) codes[size_t(i)] = uint8_t(i);
  std::array<float, 256> want;
  image_codec().codes_to_float(codes.data(), want.data(), codes.size());
  for (size_t i = 0; i < 256; ++i) EXPECT_EQ(code_floats()[i], want[i]) << "code " << i;
}

TEST(BuiltinCodec, JpegCodesAreTheModules) {
  const JpegKind kinds[] = {{"rgb420", 3, 2, 2, false}, {"rgb422", 3, 2, 1, false}, {"rgb444", 3, 1, 1, false},
                            {"progressive", 3, 2, 2, true}, {"grey", 1, 1, 1, false}};
  test::TempDir dir;
  for (const JpegKind& kind : kinds)
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{37, 23}, {64, 64}, {1, 1}, {129, 17}}) {
      const fs::path path = dir.path() / (std::string(kind.name) + "-" + std::to_string(w) + "x" + std::to_string(h) + ".jpg");
      write_test_jpeg(path, w, h, kind);
      expect_same_codes(path);
    }
}

TEST(BuiltinCodec, SharedScenesJpegTexturesDecodeAsTheModule) {
  const fs::path scenes = test::shared_scenes();
  if (scenes.empty()) GTEST_SKIP() << "no ../shared/scenes";
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(scenes)) {
    if (!entry.is_regular_file() || !is_jpeg_file(entry.path().string())) continue;
    expect_same_codes(entry.path());
    ++files;
  }
  if (files == 0) GTEST_SKIP() << "no JPEG files in " << scenes;
}

TEST(BuiltinCodec, JpegFloatsAreTheModules) {
  test::TempDir dir;
  const fs::path path = dir.path() / "floats.jpg";
  write_test_jpeg(path, 19, 11, {"rgb", 3, 2, 2, false});
  std::string error;
  const auto module = image_codec().open(path.string(), error);
  const auto builtin = open_jpeg(path.string(), error);
  ASSERT_TRUE(module && builtin) << error;
  std::vector<float> want(19 * 11 * 3), got(want.size());
  ASSERT_TRUE(module->read_rows(0, 11, 3, want.data()));
  ASSERT_TRUE(builtin->read_rows(0, 11, 3, got.data()));
  EXPECT_EQ(got, want);
}

TEST(BuiltinCodec, TruncatedJpegIsRefusedInOneLine) {
  test::TempDir dir;
  const fs::path whole = dir.path() / "whole.jpg";
  write_test_jpeg(whole, 64, 64, {"rgb", 3, 2, 2, false});
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = dir.write("cut.jpg", bytes.substr(0, bytes.size() / 2));
  try {
    Texture::load(cut, "scene.mtl line 3");
    FAIL() << "a truncated JPEG loaded";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scene.mtl line 3: cannot decode texture " + cut.string()), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(BuiltinCodec, ExrReadsBackAsWritten) {
  test::TempDir dir;
  const fs::path path = dir.path() / "out.exr";
  const int w = 7, h = 5;
  std::vector<float> rgb(size_t(w * h * 3));
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::ldexp(float(i) * 1.37f + 0.01f, int(i % 9) - 4);
  std::string error;
  ASSERT_TRUE(write_exr(path.string(), w, h, rgb.data(), error)) << error;
  const auto in = image_codec().open(path.string(), error);
  ASSERT_TRUE(in) << error;
  ASSERT_EQ(in->width(), w);
  ASSERT_EQ(in->height(), h);
  ASSERT_EQ(in->channels(), 3);
  std::vector<float> back(rgb.size());
  ASSERT_TRUE(in->read_rows(0, h, 3, back.data())) << in->error();
  EXPECT_EQ(back, rgb);
}

TEST(BuiltinCodec, PngHoldsTheModulesCodes) {
  // Every code's rounding boundary, just below, at and just above, plus out-of-range values.
  std::vector<float> values = {-1.0f, 0.0f, 1.0f, 2.0f, 0.5f};
  for (int k = 0; k < 255; ++k) {
    const float edge = (float(k) + 0.5f) / 255.0f;
    values.insert(values.end(), {std::nextafter(edge, 0.0f), edge, std::nextafter(edge, 1.0f)});
  }
  while (values.size() % 3) values.push_back(0.25f);
  const int w = int(values.size() / 3);
  test::TempDir dir;
  const fs::path ours = dir.path() / "ours.png", theirs = dir.path() / "theirs.png";
  std::string error;
  ASSERT_TRUE(write_png(ours.string(), w, 1, values.data(), error)) << error;
  ASSERT_TRUE(image_codec().write_rgb(theirs.string(), w, 1, values.data(), true, error)) << error;
  std::vector<std::vector<uint8_t>> codes;
  for (const fs::path& p : {ours, theirs}) {
    const auto in = image_codec().open(p.string(), error);
    ASSERT_TRUE(in) << error;
    ASSERT_EQ(in->width(), w);
    codes.emplace_back(values.size());
    ASSERT_TRUE(in->read_rows_u8(0, 1, 0, 3, codes.back().data())) << in->error();
  }
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(codes[0][i], codes[1][i]) << "value " << values[i];
    EXPECT_EQ(codes[0][i], float_to_code(values[i])) << "value " << values[i];
  }
}

// A quad with a JPEG texture, lit by an area light, as a scene file in `dir`.
fs::path textured_scene(const test::TempDir& dir) {
  write_test_jpeg(dir.path() / "wood.jpg", 16, 16, {"rgb", 3, 2, 2, false});
  dir.write("quad.mtl", "newmtl tex\nKd 1 1 1\nmap_Kd wood.jpg\nnewmtl light\nKd 0 0 0\nKe 5 5 5\n");
  dir.write("quad.obj",
            "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
            "usemtl tex\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n"
            "v -0.2 -0.2 2\nv 0.2 -0.2 2\nv 0.2 0.2 2\nv -0.2 0.2 2\nusemtl light\nf 5 8 7\nf 5 7 6\n");
  return dir.write("scene.json", R"({"camera": {"eye": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 60,
                                              "width": 16, "height": 16},
                                   "meshes": [{"file": "quad.obj"}]})");
}

bool stats_say_module_loaded(const fs::path& stats) {
  std::ifstream in(stats);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"image_module\""), std::string::npos) << text;
  return text.find("\"image_module\": true") != std::string::npos || text.find("\"image_module\":true") != std::string::npos;
}

TEST(BuiltinCodec, RenderWithJpegTexturesToExrLoadsNoModule) {
  test::TempDir dir;
  const fs::path scene = textured_scene(dir);
  const std::string base = "render " + scene.string() + " --gi none --quiet --stats " + (dir.path() / "s.json").string();
  auto r = test::run_cli(base + " -o " + (dir.path() / "out.exr").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(stats_say_module_loaded(dir.path() / "s.json"));
  r = test::run_cli(base + " -o " + (dir.path() / "out.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(stats_say_module_loaded(dir.path() / "s.json"));
  r = test::run_cli(base + " -o " + (dir.path() / "out.hdr").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(stats_say_module_loaded(dir.path() / "s.json"));
  // The .exr and the .hdr hold the same render (HDR keeps 8-bit mantissas under an exponent
  // shared by the pixel's channels: within 1% of its largest channel).
  const Film exr = read_image(dir.path() / "out.exr"), hdr = read_image(dir.path() / "out.hdr");
  ASSERT_EQ(exr.width, 16);
  ASSERT_EQ(hdr.width, 16);
  double sum = 0;
  for (size_t i = 0; i < exr.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float largest = std::max({exr.pixels[i][0], exr.pixels[i][1], exr.pixels[i][2]});
      EXPECT_NEAR(hdr.pixels[i][c], exr.pixels[i][c], 0.01f * largest + 1e-6f) << "pixel " << i;
      sum += exr.pixels[i][c];
    }
  EXPECT_GT(sum, 0.0) << "the quad is lit";
}

}  // namespace
}  // namespace icr
