/*
 * image_io.h: writing and reading images through OpenImageIO, chosen by extension:
 * .exr (linear float), .hdr (linear float, RGBE), .png (sRGB-encoded, clamped to [0, 1], 8 bit).
 * Writing goes to a temporary name in the same folder and is renamed on success, so a failed
 * or interrupted render never leaves a half-written image.
 */
#pragma once
#include <filesystem>

#include "film/film.h"

namespace icr {

// Throws InputError when the extension is not .exr, .hdr or .png or the folder is not writable.
void check_output_path(const std::filesystem::path& path);
void write_image(const std::filesystem::path& path, const Film& film);
Film read_image(const std::filesystem::path& path);  // RGB, linear (PNG is sRGB-decoded)

}  // namespace icr
