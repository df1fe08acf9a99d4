/*
 * assets.cpp: see assets.h.
 */
#include "scene/assets.h"

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/module.h"

namespace icr {
namespace fs = std::filesystem;

namespace {

// The folders of icrender-assets.txt beside the executable (none when there is no such file).
std::vector<fs::path> listed_folders() {
  std::vector<fs::path> out;
  const fs::path dir = executable_dir();
  if (dir.empty()) return out;
  std::ifstream list(dir / "icrender-assets.txt");
  std::string line;
  while (std::getline(list, line))
    if (!line.empty()) out.emplace_back(line);
  return out;
}

}  // namespace

AssetPaths::AssetPaths(const std::vector<std::string>& extra) {
  for (const auto& dir : extra) folders_.emplace_back(dir);
  if (const char* env = std::getenv("ICRENDER_ASSETS")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':'))
      if (!dir.empty()) folders_.emplace_back(dir);
  }
  for (auto& dir : listed_folders()) folders_.push_back(std::move(dir));
}

namespace {

// Why an absolute path names no file: "/data has no nave", "/data/nave.obj is a folder".
std::string why_missing(const fs::path& wanted) {
  std::error_code ec;
  if (fs::is_directory(wanted, ec)) return wanted.string() + " is a folder";
  if (fs::exists(wanted, ec)) return wanted.string() + " is not a regular file";
  fs::path existing = wanted.parent_path();
  fs::path missing = wanted.filename();
  while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.parent_path()) {
    missing = existing.filename();
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) return existing.string() + " is not a folder";
  return existing.string() + " has no " + missing.string();
}

}  // namespace

// The first folder of the search path (the scene file's folder first) that holds `relative`.
std::optional<fs::path> AssetPaths::find(const fs::path& relative, const fs::path& base_dir) const {
  std::error_code ec;
  if (fs::is_regular_file(base_dir / relative, ec)) return base_dir;
  for (const auto& folder : folders_)
    if (fs::is_regular_file(folder / relative, ec)) return folder;
  return std::nullopt;
}

std::string AssetPaths::searched(const fs::path& base_dir) const {
  std::string list = base_dir.string();
  for (const auto& folder : folders_) list += ", " + folder.string();
  return list;
}

fs::path AssetPaths::resolve(const std::string& relative, const fs::path& base_dir,
                             const std::string& referrer) const {
  const fs::path wanted(relative);
  std::error_code ec;
  if (wanted.is_absolute()) {
    if (fs::is_regular_file(wanted, ec)) return wanted;
    // Not searched for; but its tail may be in the search path ("sponza/sponza.obj").
    std::string message = referrer + ": '" + relative + "' not found (an absolute path is used as given: " +
                          why_missing(wanted) + ")";
    const fs::path relative_part = wanted.relative_path();
    std::vector<fs::path> parts(relative_part.begin(), relative_part.end());
    for (size_t first = 0; first < parts.size(); ++first) {
      fs::path tail;
      for (size_t i = first; i < parts.size(); ++i) tail /= parts[i];
      if (const auto folder = find(tail, base_dir))
        fail(message + "; did you mean '" + tail.string() + "' (found in " + folder->string() + ")?");
    }
    fail(message + "; to have it searched for, give it relative to a folder of the asset search path (" +
         searched(base_dir) + ") and add a folder with --assets or ICRENDER_ASSETS");
  }
  if (const auto folder = find(wanted, base_dir))
    return *folder == base_dir ? base_dir / wanted : fs::weakly_canonical(*folder / wanted, ec);
  fail(referrer + ": '" + relative + "' not found in the asset search path (" + searched(base_dir) +
       "); add a folder with --assets or ICRENDER_ASSETS");
}

}  // namespace icr
