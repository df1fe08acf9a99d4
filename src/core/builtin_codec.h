/*
 * builtin_codec.h: the image formats icrender reads and writes without the image module,
 * through the libraries that OpenImageIO itself uses for them: JPEG files are read with
 * libjpeg-turbo (as OpenImageIO's JPEG reader does: RGB or grey output, the library's default
 * decoding, so the codes are the same, byte for byte), EXR files written with OpenEXR (RGB
 * floats, ZIP compression, as the module wrote them) and PNG files with libpng (8-bit RGB).
 *
 * Why: the image module loads OpenImageIO and its hundreds of shared libraries (video, DICOM,
 * OpenVDB, OpenCV, ...): about 0.35 s of a core and 120 MiB resident per process, more than the
 * whole load of a textured scene. These three libraries load in about 2 ms and 3 MiB. Every
 * other format (TGA, TIFF, HDR, 16-bit or CMYK JPEG, reading PNG and EXR) still goes through
 * the module (core/image_codec.h dispatches).
 */
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/image_codec.h"

namespace icr {

// Whether the file's first bytes are a JPEG's (FF D8 FF); false for a file that cannot be read.
bool is_jpeg_file(const std::string& path);

// A reader for a JPEG file. Null with `error` set when the file cannot be opened or its header
// is broken; null with `error` empty when it is a JPEG that this reader leaves to the module
// (CMYK or YCCK: OpenImageIO converts those to RGB its own way).
std::unique_ptr<ImageReader> open_jpeg(const std::string& path, std::string& error);

// RGB floats (`width * height * 3`, rows top first) as a float EXR (channels R, G, B, ZIP).
bool write_exr(const std::string& path, int width, int height, const float* rgb, std::string& error);

// RGB floats in [0, 1] (sRGB-encoded by the caller) as an 8-bit PNG: each value becomes the
// code OpenImageIO's float-to-8-bit conversion gives (v * 255 clamped to [0, 255], rounded half
// away from zero).
bool write_png(const std::string& path, int width, int height, const float* rgb, std::string& error);

// The 8-bit code a float in [0, 1] is written as (write_png's conversion).
uint8_t float_to_code(float v);

}  // namespace icr
