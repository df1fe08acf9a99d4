/*
 * worker_threads.cpp: see worker_threads.h.
 */
#include "core/worker_threads.h"

#include <new>

#include <tbb/global_control.h>

namespace icr {

bool join_worker_threads() {
  tbb::task_scheduler_handle handle{tbb::attach{}};
  return tbb::finalize(handle, std::nothrow);
}

}  // namespace icr
