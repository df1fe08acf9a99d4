/*
 * view_support.h: `icrender view` as a child process for the viewer's tests: started with its
 * stdout on a pipe, the URL read from its "icrender: viewing SCENE at http://HOST:PORT/" line,
 * stopped by a signal and waited for with a deadline.
 */
#pragma once
#include <chrono>
#include <csignal>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace icr::test {

class ViewProcess {
 public:
  // Starts `binary view ARGS...` in folder `cwd`; stderr goes to `cwd/../stderr.txt`.
  ViewProcess(const std::string& binary, const std::vector<std::string>& args, const std::filesystem::path& cwd,
              const std::filesystem::path& stderr_file) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      const int err = open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (err >= 0) dup2(err, 2);
      close(out[0]);
      if (chdir(cwd.c_str()) != 0) _exit(126);
      std::vector<std::string> words = {binary, "view"};
      words.insert(words.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
    close(out[1]);
    out_ = out[0];
  }
  ~ViewProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
  }

  // The first stdout line, waiting up to `timeout`; empty if none came.
  std::string first_line(std::chrono::milliseconds timeout) {
    std::string line;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char c;
      if (read(out_, &c, 1) != 1) break;
      if (c == '\n') return line;
      line += c;
    }
    return {};
  }

  // Sends `signal` and waits up to `timeout` for the exit; the exit status, or -1 on timeout.
  int stop(int signal, std::chrono::milliseconds timeout) {
    kill(pid_, signal);
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
  bool running() { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  bool exited_ = false;
};

// "icrender: viewing SCENE at http://HOST:PORT/" -> PORT, or 0.
inline int view_port(const std::string& line) {
  static const std::regex pattern(R"(^icrender: viewing .+ at http://127\.0\.0\.1:([0-9]+)/$)");
  std::smatch m;
  return std::regex_match(line, m, pattern) ? std::stoi(m[1].str()) : 0;
}

}  // namespace icr::test
