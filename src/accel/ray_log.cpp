/*
 * ray_log.cpp: see ray_log.h.
 */
#include "accel/ray_log.h"

#include <cstring>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace icr {
namespace {
constexpr char kMagic[8] = {'I', 'C', 'R', 'R', 'A', 'Y', 'S', '1'};
}

size_t RayLog::size() const {
  size_t n = 0;
  for (const auto& rays : rays_) n += rays.size();
  return n;
}

void RayLog::write(const std::filesystem::path& path) const {
  write_stream_atomically(path, [&](std::ostream& out) {
    const uint64_t count = size();
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    for (const auto& rays : rays_)
      out.write(reinterpret_cast<const char*>(rays.data()), std::streamsize(rays.size() * sizeof(LoggedRay)));
  });
}

std::vector<LoggedRay> RayLog::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path.string() + ": cannot open");
  char magic[8];
  uint64_t count = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0) fail(path.string() + ": not an icrender ray log");
  const auto bytes = std::filesystem::file_size(path);
  if (bytes != 16 + count * sizeof(LoggedRay)) fail(path.string() + ": truncated or padded");
  std::vector<LoggedRay> rays(count);
  in.read(reinterpret_cast<char*>(rays.data()), std::streamsize(count * sizeof(LoggedRay)));
  if (!in) fail(path.string() + ": cannot read");
  return rays;
}

}  // namespace icr
