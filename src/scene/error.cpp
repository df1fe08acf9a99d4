/*
 * error.cpp: see error.h.
 */
#include "scene/error.h"

namespace icr {

void fail(const std::string& message) { throw InputError(message); }

}  // namespace icr
