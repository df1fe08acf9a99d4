/*
 * fuzz_cache_file.cpp: libFuzzer target for the irradiance-cache file reader (--cache-in).
 * The fingerprint is taken from the input's own header bytes so the fuzzer can get past the
 * scene check and reach the record parsing; the checksum still guards it.
 */
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "cache/cache_file.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  uint64_t fingerprint = 0;
  if (size >= 20) std::memcpy(&fingerprint, data + 12, 8);
  try {
    icr::read_cache_bytes(bytes, fingerprint, "fuzz", [](const icr::Record&) {});
  } catch (const icr::InputError&) {
  }
  return 0;
}
