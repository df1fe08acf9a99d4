/*
 * atomic_file.cpp: see atomic_file.h.
 */
#include "core/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "core/error.h"

namespace icr {
namespace fs = std::filesystem;
namespace {

fs::path folder_of(const fs::path& path) { return path.parent_path().empty() ? fs::path(".") : path.parent_path(); }

// Removes a temporary file when the write does not complete.
struct RemoveUnlessKept {
  fs::path path;
  bool keep = false;
  ~RemoveUnlessKept() {
    std::error_code ec;
    if (!keep) fs::remove(path, ec);
  }
};

}  // namespace

void check_writable_file(const fs::path& path) {
  const fs::path dir = folder_of(path);
  std::error_code ec;
  if (path.filename().empty()) fail(path.string() + ": not a file name");
  if (!fs::is_directory(dir, ec)) fail(path.string() + ": folder " + dir.string() + " does not exist");
  if (access(dir.c_str(), W_OK) != 0) fail(path.string() + ": folder " + dir.string() + " is not writable");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) fail(path.string() + ": exists and is not a regular file");
}

void write_file_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  check_writable_file(path);
  // The pid keeps concurrent processes writing the same target from sharing a temporary.
  RemoveUnlessKept temporary{folder_of(path) / ("." + path.stem().string() + ".tmp-" + std::to_string(getpid()) +
                                                 path.extension().string())};
  write(temporary.path);
  std::error_code ec;
  fs::rename(temporary.path, path, ec);
  if (ec) fail(path.string() + ": cannot rename the finished file into place");
  temporary.keep = true;
}

void write_stream_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  write_file_atomically(path, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    write(out);
    out.close();
    if (!out) fail(path.string() + ": cannot write");
  });
}

}  // namespace icr
