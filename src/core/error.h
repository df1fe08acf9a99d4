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

// Throws InputError(one_line(message)).
[[noreturn]] void fail(const std::string& message);

// Runs f(); an InputError from it is thrown again with `context` and a space in front. Lower
// parts name the file ("out.json: folder x does not exist"); the caller that knows which
// option named it adds the option ("--stats out.json: ...").
template <class F>
decltype(auto) with_context(const std::string& context, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    fail(context + " " + e.what());
  }
}

// `text` as one line: each run of line breaks, tabs and other control characters becomes one
// space and trailing spaces go (messages from libraries often span several lines).
std::string one_line(const std::string& text);

// While alive, file descriptor 2 goes to /dev/null: some image libraries (libpng) print their
// own messages to stderr besides returning an error, which would break the one-line rule.
// Used only around single-threaded image reading and writing.
class QuietStderr {
 public:
  QuietStderr();
  ~QuietStderr();
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace icr
