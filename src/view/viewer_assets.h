/*
 * viewer_assets.h: the page's files (data/viewer/), compiled into the program: CMake turns
 * each file into bytes of a generated source (cmake/embed_files.cmake), so that the running
 * program needs no path to them. GET / serves index.html; GET /NAME serves the others.
 */
#pragma once
#include <string_view>

namespace icr::view {

struct ViewerAsset {
  std::string_view name;  // "index.html"
  std::string_view bytes;
};

// The embedded file called `name`, or null.
const ViewerAsset* find_viewer_asset(std::string_view name);

}  // namespace icr::view
