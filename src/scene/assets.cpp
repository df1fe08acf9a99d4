/*
 * assets.cpp: see assets.h.
 */
#include "scene/assets.h"

#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace icr {
namespace fs = std::filesystem;

AssetPaths::AssetPaths(const std::vector<std::string>& extra) {
  for (const auto& dir : extra) folders_.emplace_back(dir);
  if (const char* env = std::getenv("ICRENDER_ASSETS")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':'))
      if (!dir.empty()) folders_.emplace_back(dir);
  }
  folders_.emplace_back("../shared/scenes");
  folders_.emplace_back(fs::path(ICRENDER_SOURCE_DIR) / ".." / "shared" / "scenes");
}

fs::path AssetPaths::resolve(const std::string& relative, const fs::path& base_dir,
                             const std::string& referrer) const {
  const fs::path wanted(relative);
  std::error_code ec;
  if (wanted.is_absolute()) {
    if (fs::is_regular_file(wanted, ec)) return wanted;
    fail(referrer + ": file not found: " + relative);
  }
  std::string searched = base_dir.string();
  if (fs::is_regular_file(base_dir / wanted, ec)) return base_dir / wanted;
  for (const auto& folder : folders_) {
    if (fs::is_regular_file(folder / wanted, ec)) return fs::weakly_canonical(folder / wanted, ec);
    searched += ", " + folder.string();
  }
  fail(referrer + ": '" + relative + "' not found in the asset search path (" + searched +
       "); add a folder with --assets or ICRENDER_ASSETS");
}

}  // namespace icr
