/*
 * cache_file.cpp: see cache_file.h.
 */
#include "cache/cache_file.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"

namespace icr {
namespace {

constexpr char kMagic[8] = {'I', 'C', 'R', 'C', 'A', 'C', 'H', 'E'};
constexpr size_t kFloatsPerRecord = 3 + 3 + 3 + 1 + 9 + 9;
constexpr size_t kRecordBytes = kFloatsPerRecord * 4 + 4;
constexpr size_t kHeaderBytes = 8 + 4 + 8 + 8;

template <class T>
void put(std::vector<uint8_t>& out, T value) {
  // resize + memcpy rather than insert(p, p + n): GCC 12 misreads the latter (-Warray-bounds).
  const size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));
}

template <class T>
T get(const uint8_t*& p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  p += sizeof(T);
  return value;
}

void put_vec(std::vector<uint8_t>& out, Vec3 v) {
  put(out, v.x);
  put(out, v.y);
  put(out, v.z);
}

Vec3 get_vec(const uint8_t*& p) {
  const float x = get<float>(p), y = get<float>(p), z = get<float>(p);
  return {x, y, z};
}

}  // namespace

void save_cache(const std::filesystem::path& path, const Octree& records, uint64_t fingerprint) {
  std::vector<uint8_t> out(kMagic, kMagic + 8);
  put(out, kCacheFileVersion);
  put(out, fingerprint);
  const size_t count_at = out.size();
  put(out, uint64_t(0));
  // In creation order (index order): loading then inserts them in that order, so every node
  // lists its entries as the saved cache did and lookups sum in the same order.
  std::vector<uint32_t> ids;
  records.for_each_record([&](uint32_t id) { ids.push_back(id); });
  std::sort(ids.begin(), ids.end());
  uint64_t count = 0;
  for (const uint32_t id : ids) {
    const Record r = records.record(id);
    put_vec(out, r.position);
    put_vec(out, r.normal);
    put_vec(out, r.irradiance);
    put(out, r.radius);
    for (int c = 0; c < 3; ++c) put_vec(out, r.rot_grad[c]);
    for (int c = 0; c < 3; ++c) put_vec(out, r.trans_grad[c]);
    put(out, r.level);
    ++count;
  }
  std::memcpy(out.data() + count_at, &count, sizeof count);
  put(out, fnv1a(out.data(), out.size()));

  write_stream_atomically(path, [&](std::ostream& file) {
    file.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size()));
  });
}

uint64_t read_cache_bytes(const std::vector<uint8_t>& data, uint64_t fingerprint, const std::string& where,
                          const std::function<void(const Record&)>& on_record) {
  if (data.size() < kHeaderBytes + 8 || std::memcmp(data.data(), kMagic, 8) != 0)
    fail(where + ": not an icrender cache file");
  const uint8_t* p = data.data() + 8;
  const uint32_t version = get<uint32_t>(p);
  if (version != kCacheFileVersion)
    fail(where + ": cache file version " + std::to_string(version) + ", this icrender reads version " +
         std::to_string(kCacheFileVersion));
  const uint64_t file_scene = get<uint64_t>(p);
  const uint64_t count = get<uint64_t>(p);
  if (count > (data.size() - kHeaderBytes - 8) / kRecordBytes || data.size() != kHeaderBytes + count * kRecordBytes + 8)
    fail(where + ": truncated or padded (" + std::to_string(data.size()) + " bytes for " + std::to_string(count) +
         " records)");
  uint64_t stored_sum;
  std::memcpy(&stored_sum, data.data() + data.size() - 8, 8);
  if (fnv1a(data.data(), data.size() - 8) != stored_sum) fail(where + ": checksum mismatch (the file is corrupt)");
  if (file_scene != fingerprint) fail(where + ": the cache was computed for another scene");
  std::vector<Record> records(count);
  for (uint64_t i = 0; i < count; ++i) {
    Record& r = records[i];
    r.position = get_vec(p);
    r.normal = get_vec(p);
    r.irradiance = get_vec(p);
    r.radius = get<float>(p);
    for (int c = 0; c < 3; ++c) r.rot_grad[c] = get_vec(p);
    for (int c = 0; c < 3; ++c) r.trans_grad[c] = get_vec(p);
    r.level = get<uint32_t>(p);
    bool finite = is_finite(r.position) && is_finite(r.normal) && is_finite(r.irradiance) && std::isfinite(r.radius);
    for (int c = 0; c < 3; ++c) finite = finite && is_finite(r.rot_grad[c]) && is_finite(r.trans_grad[c]);
    if (!finite || !(r.radius > 0) || std::fabs(length(r.normal) - 1) > 1e-3f || r.level > 64)
      fail(where + ": record " + std::to_string(i) + " holds invalid values");
  }
  for (const Record& r : records) on_record(r);  // only once the whole file is known good
  return count;
}

uint64_t load_cache(const std::filesystem::path& path, IrradianceCache& cache, uint64_t fingerprint) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(where + ": file not found");
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(where + ": cannot open");
  const std::vector<uint8_t> data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  // publish: in the file's order straight into the shared records, for every variant alike (LW
  // would otherwise merge them in its local octree's walk order).
  const uint64_t count = read_cache_bytes(data, fingerprint, where, [&](const Record& r) { cache.publish(r); });
  cache.end_frame();
  return count;
}

}  // namespace icr
