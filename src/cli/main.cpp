/*
 * main.cpp: the icrender executable. The command line is documented in README.md and by
 * `icrender --help`; the code is in cli.cpp, so that tests can run it in-process. oneTBB's
 * workers are joined before exit (core/worker_threads.h), as the tests' main() does: the CLI
 * tests run this executable under AddressSanitizer's leak check too.
 */
#include "cli/cli.h"
#include "core/worker_threads.h"

int main(int argc, char** argv) {
  const int status = icr::cli::run_command_line(argc, argv);
  icr::join_worker_threads();  // false (workers left running) changes nothing the user sees
  return status;
}
