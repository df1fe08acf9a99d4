/*
 * texture_loads.h: a scene's textures decoded in parallel, one oneTBB task a file, while the
 * meshes go on loading. add() reserves the texture's slot in Scene::textures and starts its
 * task (which waits for the image module where it still loads: core/image_codec.h);
 * finish() waits for every task, puts the textures in their slots and rethrows the first
 * error in the order the textures were added, so a scene with several bad files reports the
 * same one as a serial load. The destructor cancels and waits for tasks left running (a load
 * that failed elsewhere).
 */
#pragma once
#include <deque>
#include <exception>
#include <filesystem>
#include <string>

#include <tbb/task_group.h>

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
  // Waits, moves the textures into `scene`, rethrows the first failure; notes in
  // scene.report.times the wait and the tasks' summed decoding seconds.
  void finish(Scene& scene);

 private:
  struct Slot {
    int index = 0;
    Texture texture;
    std::exception_ptr error;
    double seconds = 0;  // the task's decoding time
  };
  std::deque<Slot> slots_;  // a deque: adding slots leaves the running tasks' references valid
  tbb::task_group tasks_;
};

}  // namespace icr
