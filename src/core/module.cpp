/*
 * module.cpp: see module.h.
 */
#include "core/module.h"

#include <dlfcn.h>

namespace icr {
namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::vector<fs::path> module_folders() {
  const fs::path dir = executable_dir();
  if (dir.empty()) return {};
  return {dir, (dir.parent_path() / "lib" / "icrender").lexically_normal()};
}

namespace {

fs::path find_module(const char* file_name) {
  for (const fs::path& folder : module_folders()) {
    std::error_code ec;
    if (fs::is_regular_file(folder / file_name, ec)) return folder / file_name;
  }
  return {};
}

// "A nor B": the folders searched, for the message of a missing module.
std::string folders_tried() {
  std::string list;
  for (const fs::path& folder : module_folders()) list += (list.empty() ? "" : " nor ") + folder.string();
  return list.empty() ? "any folder (the executable's folder is unknown)" : list;
}

}  // namespace

bool module_available(const char* file_name) { return !find_module(file_name).empty(); }

void* module_entry(const char* file_name, const char* symbol, const char* what, std::string& error) {
  const fs::path path = find_module(file_name);
  if (path.empty()) {
    error = std::string(what) + " " + file_name + " was not found in " + folders_tried();
    return nullptr;
  }
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: lives as long as the process
  if (!module) {
    const char* why = dlerror();
    error = std::string("cannot load ") + what + " " + path.string() + ": " + (why ? why : "unknown error");
    return nullptr;
  }
  void* entry = dlsym(module, symbol);
  if (!entry) error = std::string(what) + " " + path.string() + " is from another icrender build (no " + symbol + ")";
  return entry;
}

}  // namespace icr
