/*
 * rng.h: counter-based random numbers. A stream is keyed by (pixel, sample, purpose), so a
 * pixel's samples never depend on which thread drew them or in which order tiles ran.
 */
#pragma once
#include <cstdint>

namespace icr {

// PCG-style integer hash (Jarkko & Olano 2020, "Hash Functions for GPU Rendering").
inline uint32_t hash_u32(uint32_t v) {
  const uint32_t state = v * 747796405u + 2891336453u;
  const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

inline uint32_t hash_combine(uint32_t a, uint32_t b) { return hash_u32(a ^ (hash_u32(b) + 0x9e3779b9u + (a << 6) + (a >> 2))); }

// A small PCG32 generator seeded from a hashed key.
class Rng {
 public:
  explicit Rng(uint32_t key_a, uint32_t key_b = 0, uint32_t key_c = 0)
      : state_(splitmix64(splitmix64((uint64_t(key_a) << 32) | key_b) ^ (uint64_t(key_c) * 0x9e3779b97f4a7c15ull))) {
    next_u32();
  }
  uint32_t next_u32() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + 1442695040888963407ull;
    const uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1): 24 random mantissa bits, never exactly 1.
  float uniform() { return float(next_u32() >> 8) * (1.0f / 16777216.0f); }

 private:
  // A full-avalanche 64-bit mix (Steele et al.), so distinct keys give distinct streams.
  static uint64_t splitmix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  uint64_t state_;
};

}  // namespace icr
