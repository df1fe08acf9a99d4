/*
 * animation.h: camera paths for --frames F.
 * - orbit: a 360-degree turn of the eye around the look-at point, about the up axis, at the
 *   eye's distance and height (the paper's animations); frame f of F is at 360 f / F degrees.
 * - keyframes: the scene file's "camera_path" (eye, look_at, up per key), spread evenly over
 *   the frames and interpolated linearly.
 * - otherwise every frame uses the scene's camera.
 */
#pragma once
#include "scene/scene_desc.h"

namespace icr {

CameraDesc camera_for_frame(const SceneDesc& desc, int frame, int frames, bool orbit);

// Frames are numbered from 1: "out.png" with frame index 2 (0-based) of many -> "out_0003.png";
// a single frame keeps the name.
std::filesystem::path frame_path(const std::filesystem::path& output, int frame, int frames);

}  // namespace icr
