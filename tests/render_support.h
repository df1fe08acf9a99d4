/*
 * render_support.h: rendering a scene in-process for tests: load, override settings,
 * render with a given cache variant and thread count, return the image and statistics.
 */
#pragma once
#include <functional>

#include "render/renderer.h"
#include "scene/assets.h"
#include "scene/scene.h"

namespace icr::test {

struct RenderOutput {
  Film film;
  RenderStats stats;
};

inline SceneDesc load_desc(const std::filesystem::path& file) { return load_scene_desc(file, AssetPaths()); }

// Renders `frames` frames of one scene with one cache; returns the last frame.
inline RenderOutput render_desc(const SceneDesc& desc, CacheVariant variant = CacheVariant::wf, int threads = 1,
                                int frames = 1) {
  const Scene scene = load_scene(desc);
  RenderOptions options;
  options.threads = threads;
  options.cache = variant;
  RenderOutput out;
  Renderer renderer(scene, desc, options);
  for (int f = 0; f < frames; ++f) {
    out.stats = RenderStats();
    out.film = renderer.render_frame(out.stats);
  }
  return out;
}

}  // namespace icr::test
