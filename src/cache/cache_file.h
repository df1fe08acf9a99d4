/*
 * cache_file.h: saving and loading an irradiance cache (--cache-out, --cache-in), so that a
 * later render or a second run of an animation starts warm.
 *
 * Layout (little-endian): magic "ICRCACHE", format version (u32), scene fingerprint (u64),
 * record count (u64), then per record its fields as floats (position, normal, irradiance,
 * radius, gradients) and its bounce level, then an FNV-1a checksum (u64) of everything before
 * it. A truncated, corrupt or foreign file, or one from another scene or version, is refused
 * with an InputError naming the file. Saving writes a temporary file and renames it.
 */
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cache/cache.h"

namespace icr {

constexpr uint32_t kCacheFileVersion = 1;

void save_cache(const std::filesystem::path& path, const Octree& records, uint64_t fingerprint);
// Publishes every record of the file into `cache`, in file order; returns how many. `fingerprint` is the
// scene's (scene_fingerprint): a file made for another scene is refused.
uint64_t load_cache(const std::filesystem::path& path, IrradianceCache& cache, uint64_t fingerprint);

// The reader behind load_cache on bytes in memory (also the fuzzing entry point): validates
// everything, then calls on_record for each record. `where` prefixes error messages.
uint64_t read_cache_bytes(const std::vector<uint8_t>& data, uint64_t fingerprint, const std::string& where,
                          const std::function<void(const Record&)>& on_record);

}  // namespace icr
