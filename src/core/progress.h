/*
 * progress.h: a progress line on stderr ("[ 42%] 1.3 s elapsed, 1.8 s left") for renders
 * that run longer than a second; silent with --quiet. Any thread may report a finished tile.
 */
#pragma once
#include <atomic>
#include <chrono>
#include <string>

namespace icr {

class Progress {
 public:
  Progress(bool enabled, std::string label);
  void start(size_t total_units);
  void advance(size_t units = 1);  // thread-safe
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  std::string label_;
  size_t total_ = 1;
  std::atomic<size_t> done_{0};
  std::atomic<int64_t> last_print_ms_{0};
  std::atomic<bool> printed_{false};
  Clock::time_point start_;
};

}  // namespace icr
