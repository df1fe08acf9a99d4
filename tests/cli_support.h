/*
 * cli_support.h: running the icrender command line inside the test process, through the
 * library entry point icr::cli::run_command_line, with what it writes to stdout and stderr
 * captured (file descriptors 1 and 2 go to a temporary file for the call). A command costs
 * no process start-up, so tables of command lines run in milliseconds; tests of the exit code
 * and stream contract of the real executable use run_cli (support.h) for a few rows instead.
 * Arguments come as a list, or as one string split at spaces (no quoting).
 */
#pragma once
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "cli/cli.h"
#include "support.h"

namespace icr::test {

inline CliResult run_cli_in_process(std::vector<std::string> words) {
  words.insert(words.begin(), "icrender");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  FILE* capture = std::tmpfile();
  const int saved_out = dup(1), saved_err = dup(2);
  dup2(fileno(capture), 1);
  dup2(fileno(capture), 2);
  CliResult result;
  result.exit_code = icr::cli::run_command_line(int(words.size()), argv.data());
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  close(saved_out);
  close(saved_err);
  std::rewind(capture);
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, capture)) > 0;) result.output.append(buffer, n);
  std::fclose(capture);
  return result;
}

inline CliResult run_cli_in_process(const std::string& args) {
  std::vector<std::string> words;
  std::istringstream in(args);
  for (std::string word; in >> word;) words.push_back(word);
  return run_cli_in_process(std::move(words));
}

}  // namespace icr::test
