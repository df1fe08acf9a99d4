/*
 * support.h: helpers shared by the tests: running the icrender binary, temporary folders,
 * finding the shared scenes, and building scenes in code.
 */
#pragma once
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace icr::test {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `binary <args>` through the shell, capturing both streams.
inline CliResult run_program(const std::string& binary, const std::string& args) {
  const std::string command = binary + " " + args + " 2>&1";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return result;
}

// Runs `icrender <args>`.
inline CliResult run_cli(const std::string& args) { return run_program(ICRENDER_BIN, args); }

// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "icrender-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// ../shared/scenes next to the source tree (or ICRENDER_SHARED_SCENES); empty when absent.
inline std::filesystem::path shared_scenes() {
  if (const char* env = std::getenv("ICRENDER_SHARED_SCENES")) return env;
  const auto p = std::filesystem::path(ICRENDER_SOURCE_DIR) / ".." / "shared" / "scenes";
  return std::filesystem::is_directory(p) ? p : std::filesystem::path();
}

inline std::filesystem::path source_dir() { return ICRENDER_SOURCE_DIR; }

}  // namespace icr::test
