/*
 * module.h: finding and loading icrender's optional modules (shared libraries dlopen'ed at run
 * time, so that a process pays for a heavy dependency only when it uses it): the image module
 * (libicrender_oiio.so, OpenImageIO) and the MPI module (libicrender_mpi.so, OpenMPI).
 *
 * A module is looked for in the running executable's folder (the build folder's layout), then in
 * ../lib/icrender beside that folder (an install's layout: bin/icrender, lib/icrender/). No path
 * of the build machine is compiled in. Each module exports one extern "C" entry point that
 * returns a versioned table or object; a module from another build is refused.
 */
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace icr {

// The folder of the running executable (from /proc/self/exe); empty when unknown.
std::filesystem::path executable_dir();

// The folders searched for modules, in order (empty when the executable's folder is unknown).
std::vector<std::filesystem::path> module_folders();

// The entry point `symbol` of module `file_name` (e.g. "libicrender_oiio.so"), loading the module
// if needed (it is never unloaded). Null with `error` set, naming the folders tried, when the
// module is missing, cannot be loaded or lacks the symbol. `what` names the module in messages
// ("the image module").
void* module_entry(const char* file_name, const char* symbol, const char* what, std::string& error);

// Whether the module file exists where module_entry would look for it (nothing is loaded).
bool module_available(const char* file_name);

}  // namespace icr
