/*
 * context.h: what the light-transport code reads while rendering: the scene, its Embree
 * acceleration structure, the lights, the camera and the render settings. Read-only, shared
 * by all threads.
 */
#pragma once
#include "accel/accel.h"
#include "light/lights.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace icr {

struct ShadingContext {
  const Scene& scene;
  const Accel& accel;
  const Lights& lights;
  const Camera& camera;
  const RenderSettings& settings;
};

}  // namespace icr
