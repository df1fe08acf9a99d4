/*
 * render_command.h: `icrender render`: load, check everything that can be checked, render
 * the frames, then write the images, the cache file, the video and the statistics.
 */
#pragma once
#include "cli/options.h"

namespace icr::cli {

// Throws InputError (and CacheFull) on failure, after removing anything it wrote.
int run_render(const Options& o);

}  // namespace icr::cli
