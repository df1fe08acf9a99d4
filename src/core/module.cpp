/*
 * module.cpp: see module.h.
 */
#include "core/module.h"

#include <dlfcn.h>

#include <filesystem>
#include <vector>

namespace icr {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> module_candidates(const char* file_name) {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / file_name);
  out.push_back(fs::path(ICRENDER_MODULE_DIR) / file_name);
  return out;
}

fs::path find_module(const char* file_name) {
  for (const fs::path& path : module_candidates(file_name)) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return path;
  }
  return {};
}

}  // namespace

bool module_available(const char* file_name) { return !find_module(file_name).empty(); }

void* module_entry(const char* file_name, const char* symbol, const char* what, std::string& error) {
  const fs::path path = find_module(file_name);
  if (path.empty()) {
    error = std::string(what) + " " + file_name + " was not found beside the executable nor in " + ICRENDER_MODULE_DIR;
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
