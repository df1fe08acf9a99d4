/*
 * error.h: the one exception type for bad input. Its message is a single line that names the
 * culprit (file, line, field or option); the CLI prints it and exits non-zero.
 */
#pragma once
#include <stdexcept>
#include <string>

namespace icr {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& message);

}  // namespace icr
