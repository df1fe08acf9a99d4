/*
 * sampling.cpp: see sampling.h.
 */
#include "core/sampling.h"
#include "core/rng.h"

namespace icr {

Vec3 cosine_hemisphere(float u, float v) {
  const float sin_theta = std::sqrt(u);
  const float cos_theta = std::sqrt(std::max(0.0f, 1.0f - u));
  const float phi = 2.0f * kPi * v;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

void uniform_triangle(float u, float v, float& b0, float& b1) {
  if (v > u) {
    b0 = u / 2;
    b1 = v - b0;
  } else {
    b1 = v / 2;
    b0 = u - b1;
  }
}

Vec3 uniform_cone(float u, float v, float cos_max) {
  const float cos_theta = 1.0f - u * (1.0f - cos_max);
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * kPi * v;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

Vec3 uniform_cone_from_height(float u, float v, float one_minus_cos_max) {
  const float h = u * one_minus_cos_max;  // 1 - cos(theta)
  const float sin_theta = std::sqrt(std::max(0.0f, h * (2 - h)));
  const float phi = 2.0f * kPi * v;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), 1 - h};
}

void stratum_2d(int i, int n, uint32_t scramble, int& sx, int& sy) {
  // A bijective scramble of [0, n*n): an affine permutation with an odd multiplier is not one
  // unless the multiplier is coprime to n*n, so use cyclic shifts instead: rows by one per-pixel
  // shift, columns by another plus the row index (a Latin-square offset). The n samples of one
  // row (i / n) share a stratum row, distinct per row, and cover its columns once each, so every
  // stratum comes exactly once.
  const int row = i / n, col = i % n;
  const uint32_t shift_x = hash_u32(scramble) % uint32_t(n);
  const uint32_t shift_y = hash_u32(scramble ^ 0x5bd1e995u) % uint32_t(n);
  sx = int((uint32_t(col) + shift_x + uint32_t(row)) % uint32_t(n));  // Latin-square offset per row
  sy = int((uint32_t(row) + shift_y) % uint32_t(n));
}

namespace {

uint32_t reverse_bits(uint32_t x) {
  x = __builtin_bswap32(x);  // the bytes' order, then the bits within each byte
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
}

// A hashed permutation of 32-bit words in which each bit depends only on the bits below it
// (Laine & Karras 2011, the constants of Burley 2020). On bit-reversed words it is an Owen
// scramble; the sequences below stay in the reversed domain between steps, since every
// reversal there would be undone by the next.
uint32_t laine_karras(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Sobol's second dimension of index reverse_bits(r), itself bit-reversed: its generator's
// columns, reversed, are w_0 = 1, w_(b+1) = w_b ^ (w_b << 1), and index bit b is bit 31 - b of
// r. One table per byte of r: four lookups, where a loop over the index's 32 bits (a scrambled
// index has them all) took a fifth of the camera samples' own time on the Cornell box.
struct ReversedSobolTables {
  uint32_t byte[4][256];
  constexpr ReversedSobolTables() : byte() {
    uint32_t column[32] = {};  // column[p]: for bit p of r, that is index bit 31 - p
    uint32_t w = 1;
    for (int b = 0; b < 32; ++b, w ^= w << 1) column[31 - b] = w;
    for (int m = 0; m < 4; ++m)
      for (uint32_t value = 0; value < 256; ++value) {
        uint32_t x = 0;
        for (int t = 0; t < 8; ++t)
          if (value & (1u << t)) x ^= column[8 * m + t];
        byte[m][value] = x;
      }
  }
};
constexpr ReversedSobolTables kReversedSobol;

uint32_t reversed_sobol_second(uint32_t r) {
  return kReversedSobol.byte[0][r & 0xffu] ^ kReversedSobol.byte[1][(r >> 8) & 0xffu] ^
         kReversedSobol.byte[2][(r >> 16) & 0xffu] ^ kReversedSobol.byte[3][r >> 24];
}

float unit_float(uint32_t fraction) { return std::min(float(fraction >> 8) * 0x1p-24f, 0x1.fffffep-1f); }

}  // namespace

void progressive_2d(uint32_t i, uint32_t scramble, float& u, float& v) {
  // The index is shuffled within aligned blocks of every power of 2 (an Owen scramble of its
  // reversed bits), so a prefix of 2^k points is still one such block of Sobol points; two
  // sequences of one pixel (its jitter, its light points) so pair up at random. The first
  // dimension is the index reversed, which its Owen scramble reverses back.
  const uint32_t seed = hash_u32(scramble);
  const uint32_t reversed_index = laine_karras(reverse_bits(i), seed);
  const uint32_t index = reverse_bits(reversed_index);
  u = unit_float(reverse_bits(laine_karras(index, hash_u32(seed ^ 0x68bc21ebu))));
  v = unit_float(reverse_bits(laine_karras(reversed_sobol_second(reversed_index), hash_u32(seed ^ 0x02e5be93u))));
}

float progressive_1d(uint32_t i, uint32_t scramble) {
  return unit_float(reverse_bits(laine_karras(i, hash_u32(scramble ^ 0x27d4eb2fu))));
}

float stratified_1d(int i, int n, uint32_t scramble, float jitter) {
  const uint32_t stratum = (uint32_t(i) + hash_u32(scramble ^ 0x27d4eb2fu)) % uint32_t(n);
  return std::min((float(stratum) + jitter) / float(n), 0x1.fffffep-1f);
}

}  // namespace icr
