/*
 * fuzz_support.h: what the libFuzzer targets share. work_dir(name): the target's private
 * scratch folder, <temp>/icrender-fuzz-NAME-PID, made on the first call and removed with what
 * is in it when the process exits (the fuzzer writes its inputs there as files, since the
 * loaders read files). One name per process: later calls return the first call's folder.
 */
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace icr::fuzz {

inline std::filesystem::path work_dir(const std::string& name) {
  struct Folder {
    std::filesystem::path path;
    explicit Folder(const std::string& n)
        : path(std::filesystem::temp_directory_path() / ("icrender-fuzz-" + n + "-" + std::to_string(getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ec;  // at exit: nothing to report to
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder(name);  // C++ statics: made once, removed at exit
  return folder.path;
}

}  // namespace icr::fuzz
