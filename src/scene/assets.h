/*
 * assets.h: the asset search path. A relative path in a scene file resolves against the scene
 * file's folder first, then each folder given with --assets, then ICRENDER_ASSETS
 * (colon-separated), then the folders listed in icrender-assets.txt beside the running
 * executable (one a line, a relative one from the working directory), when that file exists:
 * CMake writes it into the build folder (../shared/scenes from the working directory and beside
 * the source tree) and never installs it, so an installed icrender holds no path of the build
 * machine. An absolute path is used as given; when it names no file, the message
 * says why and suggests a tail of it that the search path finds.
 */
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace icr {

class AssetPaths {
 public:
  // extra: folders from --assets, searched before the environment and icrender-assets.txt.
  explicit AssetPaths(const std::vector<std::string>& extra = {});
  // The first existing file for `relative`; throws InputError naming `referrer` and every
  // folder searched when none exists.
  std::filesystem::path resolve(const std::string& relative, const std::filesystem::path& base_dir,
                                const std::string& referrer) const;
  const std::vector<std::filesystem::path>& folders() const { return folders_; }

 private:
  std::optional<std::filesystem::path> find(const std::filesystem::path& relative,
                                            const std::filesystem::path& base_dir) const;
  std::string searched(const std::filesystem::path& base_dir) const;  // "base_dir, folder, ..."
  std::vector<std::filesystem::path> folders_;
};

}  // namespace icr
