/*
 * cli.h: the icrender command as a library entry point, so that tests can run command lines
 * in-process (no process start-up per case) while main() stays one line.
 *
 * Contract: --help and --version print to stdout and return 0; every failure prints one line
 * "icrender: error: ..." to stderr naming the file, field or option, and returns non-zero
 * without leaving an image or statistics file behind.
 */
#pragma once

namespace icr::cli {

int run_command_line(int argc, char** argv);

}  // namespace icr::cli
