/*
 * clock.h: the one wall clock of icrender's timings (phases, record and merge times), and the
 * seconds elapsed since a reading of it.
 */
#pragma once
#include <chrono>

namespace icr {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace icr
