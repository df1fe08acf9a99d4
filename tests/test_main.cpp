/*
 * test_main.cpp: the main() of every test executable: GoogleTest's, then oneTBB's workers
 * joined before the process exits (core/worker_threads.h), so that no worker is still exiting
 * while AddressSanitizer's leak check stops the threads at exit. ICRENDER_TEST_THREADS_VERBOSE
 * set: it says whether they were joined; ICRENDER_TEST_KEEP_WORKERS set: it leaves them running
 * (the old exit, for comparing the two under ASan).
 */
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "core/worker_threads.h"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  const bool joined = !std::getenv("ICRENDER_TEST_KEEP_WORKERS") && icr::join_worker_threads();
  if (std::getenv("ICRENDER_TEST_THREADS_VERBOSE"))
    std::fprintf(stderr, "test_main: TBB worker threads %s\n", joined ? "joined" : "NOT joined (TBB still in use)");
  return result;
}
