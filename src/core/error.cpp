/*
 * error.cpp: see error.h.
 */
#include "core/error.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace icr {

std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_break = false;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      if (!in_break && !out.empty() && out.back() != ' ') out.push_back(' ');
      in_break = true;
    } else {
      out.push_back(ch);
      in_break = false;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

void fail(const std::string& message) { throw InputError(one_line(message)); }

QuietStderr::QuietStderr() {
  std::fflush(stderr);
  std::cerr.flush();
  const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  saved_ = fcntl(2, F_DUPFD_CLOEXEC, 3);
  if (saved_ >= 0 && dup2(null, 2) < 0) {
    close(saved_);
    saved_ = -1;
  }
  close(null);
}

QuietStderr::~QuietStderr() {
  if (saved_ < 0) return;
  std::fflush(stderr);
  std::cerr.flush();
  dup2(saved_, 2);
  close(saved_);
}

}  // namespace icr
