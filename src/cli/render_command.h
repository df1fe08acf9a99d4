/*
 * render_command.h: `icrender render`: load, check everything that can be checked, render
 * the frames, then write the images, the cache file, the video and the statistics.
 */
#pragma once
#include "cli/options.h"
#include "core/error.h"
#include "render/cluster.h"

namespace icr::cli {

// A failure every rank of several agreed on (render_command.cpp's settle): one rank reports it
// as AgreedFailure, the others end quietly with QuietFailure, and no rank needs to end the others.
struct AgreedFailure : InputError {
  using InputError::InputError;
};
struct QuietFailure {};

// Renders on this process's rank of `cluster` (rank 0 of 1 alone); rank 0 writes the outputs.
// Throws InputError (and CacheFull) on failure, after removing anything it wrote.
int run_render(const Options& o, Cluster& cluster);

}  // namespace icr::cli
