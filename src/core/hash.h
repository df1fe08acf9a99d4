/*
 * hash.h: FNV-1a (64-bit) over bytes: the cache file's checksum and the scene fingerprint.
 * Not cryptographic; it detects corruption and mismatched scenes, not tampering.
 */
#pragma once
#include <cstddef>
#include <cstdint>

namespace icr {

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ull;

inline uint64_t fnv1a(const void* data, size_t n, uint64_t h = kFnvOffset) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  return h;
}

}  // namespace icr
