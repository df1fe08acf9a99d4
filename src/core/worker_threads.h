/*
 * worker_threads.h: joining oneTBB's worker threads before the process exits.
 *
 * oneTBB starts its workers on first use and, left alone, lets them run on until the process
 * exits: libtbb's own finalisation (at exit, among the shared libraries' destructors) tells them
 * to stop and does not wait. A worker still unwinding then races the rest of exit; under
 * LeakSanitizer, whose exit-time check stops every thread and reads its stack, a worker whose
 * stack goes away meanwhile crashes the check ("Tracer caught signal 11") and the process
 * exits non-zero with every test passed. join_worker_threads() ends that race: called at the
 * end of main, once every arena and parallel algorithm is done (and no other thread uses
 * TBB), it blocks until all workers have exited (tbb::finalize).
 */
#pragma once

namespace icr {

// True when every worker has exited; false (workers left running, nothing else changed) where
// TBB is still in use elsewhere: a task_arena alive, another thread inside TBB.
bool join_worker_threads();

}  // namespace icr
