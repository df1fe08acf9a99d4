/*
 * main.cpp: the icrender executable. The command line is documented in README.md and by
 * `icrender --help`; the code is in cli.cpp, so that tests can run it in-process.
 *
 * oneTBB's workers are not joined before exit here, unlike the tests' main(): tbb::finalize
 * waits until every worker has been scheduled and has exited, which on a loaded machine took
 * up to 0.4 s after the viewer's SIGTERM (0.02 s without) and broke its stop-within-a-second
 * contract; exit ends them at once.
 */
#include "cli/cli.h"

int main(int argc, char** argv) { return icr::cli::run_command_line(argc, argv); }
