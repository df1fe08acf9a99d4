/*
 * texture_loads.h: a scene's textures decoded in parallel, one oneTBB task a file, while the
 * meshes go on loading (and the acceleration structure is built: cli/render_command.cpp).
 * add() reserves the texture's slot in Scene::textures and starts its task (which waits for
 * the image module where it still loads: core/image_codec.h); finish() waits for every task,
 * puts the textures in their slots and rethrows the first error in the order the textures were
 * added, so a scene with several bad files reports the same one as a serial load, then reports
 * the textures that name no file (fail_missing_textures). The tasks run in an arena of their
 * own: a thread waiting inside another parallel algorithm (Embree's build) never takes one of
 * them, which could block it until the image module is loaded. The destructor cancels and
 * waits for tasks left running (a load that failed elsewhere).
 * A JPEG decodes without the image module (core/builtin_codec.h); the first texture of another
 * format starts the module's load in a thread of its own (core/image_codec.h's preload).
 */
#pragma once
#include <deque>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "core/image_codec.h"
#include "scene/scene.h"

namespace icr {

class TextureLoads {
 public:
  TextureLoads() = default;
  ~TextureLoads();
  TextureLoads(const TextureLoads&) = delete;
  TextureLoads& operator=(const TextureLoads&) = delete;

  // The index the texture will have in scene.textures (an empty texture until finish()).
  int add(Scene& scene, const std::filesystem::path& file, const std::string& referrer, Texture::Values values);
  // Textures that name no file, reported by finish() after the textures that fail to decode.
  std::vector<MissingTexture> missing;
  // Waits, moves the textures into `scene`, rethrows the first failure; notes in
  // scene.report.times the wait and the tasks' summed decoding seconds. Once only.
  void finish(Scene& scene);
  bool finished() const { return finished_; }

 private:
  struct Slot {
    int index = 0;
    Texture texture;
    std::exception_ptr error;
    double seconds = 0;  // the task's decoding time
  };
  std::deque<Slot> slots_;  // a deque: adding slots leaves the running tasks' references valid
  std::optional<ImageCodecPreload> module_;  // started by the first texture that needs the module
  tbb::task_arena arena_;
  tbb::task_group tasks_;
  bool finished_ = false;
};

// load_scene (scene/scene.h) returning while the textures still decode in `textures`:
// Scene::textures holds them once textures.finish(scene) returns (which throws for a texture
// that cannot be read, then for textures that name no file). Until then everything but the
// textures is there (defined in scene.cpp).
Scene load_scene(const SceneDesc& desc, TextureLoads& textures);

}  // namespace icr
