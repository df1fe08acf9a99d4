/*
 * png_encode.h: a film as an sRGB PNG in memory (libpng), for GET /image.png: linear radiance
 * clamped to [0, 1] and sRGB-encoded, 8 bits, as icrender's PNG files. Fast zlib level: the
 * viewer encodes after every pass and waits for it.
 */
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "film/film.h"

namespace icr::view {

// RGB8 rows, top first: width * height * 3 bytes.
std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb);

// The film's pixels sRGB-encoded (as write_image does for .png).
std::vector<uint8_t> film_to_srgb8(const Film& film);

}  // namespace icr::view
