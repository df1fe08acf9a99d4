/*
 * progress.cpp: see progress.h.
 */
#include "core/progress.h"

#include <cstdio>

namespace icr {

Progress::Progress(bool enabled, std::string label) : enabled_(enabled), label_(std::move(label)) {}

void Progress::start(size_t total) {
  total_ = total ? total : 1;
  done_.store(0, std::memory_order_relaxed);  // before the pass's tasks start
  start_ = Clock::now();
  last_print_ms_.store(0, std::memory_order_relaxed);
}

void Progress::advance(size_t units) {
  // relaxed: the count only feeds a progress display.
  const size_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
  if (!enabled_) return;
  const int64_t now_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start_).count();
  int64_t last = last_print_ms_.load(std::memory_order_relaxed);  // relaxed: a rate limiter only
  if (now_ms < 1000 || now_ms - last < 250) return;
  // relaxed: whichever thread wins prints; losing a print is harmless.
  if (!last_print_ms_.compare_exchange_strong(last, now_ms, std::memory_order_relaxed)) return;
  const double elapsed = double(now_ms) / 1000.0;
  const double share = double(done) / double(total_);
  const double left = share > 0 ? elapsed * (1 - share) / share : 0;
  std::fprintf(stderr, "\r%s [%3d%%] %.1f s elapsed, %.1f s left   ", label_.c_str(), int(share * 100), elapsed, left);
  printed_.store(true, std::memory_order_relaxed);  // relaxed: read by finish() after the pass joined
}

void Progress::finish() {
  if (enabled_ && printed_.load(std::memory_order_relaxed)) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    std::fprintf(stderr, "\r%s [100%%] %.1f s                      \n", label_.c_str(), elapsed);
  }
}

}  // namespace icr
