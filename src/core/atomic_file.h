/*
 * atomic_file.h: writing an output file so that it is either complete or absent. Every
 * output of icrender (images, --stats, --cache-out) goes through here: the bytes go to a
 * temporary file beside the target (same folder, same extension, so writers that choose a
 * format by name still do), which is renamed onto the target only once it is complete.
 *
 * Errors are InputErrors that start with the path ("out.exr: folder x does not exist");
 * the caller that knows which option named the path puts the option in front.
 */
#pragma once
#include <filesystem>
#include <functional>
#include <ostream>

namespace icr {

// Throws unless `path` names a file that can be created or replaced: a file name in an
// existing, writable folder, and not an existing folder or special file.
void check_writable_file(const std::filesystem::path& path);

// Checks `path`, calls write(temporary) and renames the temporary onto `path`. When write
// throws, or the rename fails, the temporary is removed and nothing is left behind.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write);

// The same for writers of a stream: write(out) fills the temporary file, opened in binary;
// a stream that fails is "PATH: cannot write".
void write_stream_atomically(const std::filesystem::path& path, const std::function<void(std::ostream& out)>& write);

}  // namespace icr
