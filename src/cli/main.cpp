/*
 * main.cpp: the icrender executable. The command line is documented in README.md and by
 * `icrender --help`; the code is in cli.cpp, so that tests can run it in-process.
 */
#include "cli/cli.h"

int main(int argc, char** argv) { return icr::cli::run_command_line(argc, argv); }
