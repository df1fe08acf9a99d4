/*
 * module.h: finding and loading icrender's optional modules (shared libraries dlopen'ed at run
 * time, so that a process pays for a heavy dependency only when it uses it): the image module
 * (libicrender_oiio.so, OpenImageIO) and the MPI module (libicrender_mpi.so, OpenMPI).
 *
 * A module is looked for beside the running executable, then in the build folder it was built
 * in (ICRENDER_MODULE_DIR). Each module exports one extern "C" entry point that returns a
 * versioned table or object; a module from another build is refused.
 */
#pragma once
#include <string>

namespace icr {

// The entry point `symbol` of module `file_name` (e.g. "libicrender_oiio.so"), loading the module
// if needed (it is never unloaded). Null with `error` set, naming the paths tried, when the
// module is missing, cannot be loaded or lacks the symbol. `what` names the module in messages
// ("the image module").
void* module_entry(const char* file_name, const char* symbol, const char* what, std::string& error);

// Whether the module file exists where module_entry would look for it (nothing is loaded).
bool module_available(const char* file_name);

}  // namespace icr
