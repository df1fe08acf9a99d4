/*
 * camera_json.h: the viewer's cameras as JSON, {"eye": [x, y, z], "look_at": [x, y, z],
 * "up": [x, y, z], "fov": degrees}: reading a POST /camera body (each field optional, the
 * others kept from the current camera) and writing the current camera.
 *
 * A body that is not a JSON object, names an unknown field, holds something other than three
 * finite numbers (or one for fov), or gives a camera that cannot render (eye at look_at, up
 * along the view, fov outside (0, 180)) throws InputError with one line naming the field.
 */
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "scene/camera.h"

namespace icr::view {

// A request body as a JSON object; throws InputError "WHAT: malformed JSON: ..." (nlohmann's
// reason: where it stopped, or the number that overflowed) or "WHAT: expected a JSON object".
nlohmann::json parse_object(const std::string& body, const std::string& what);

// `current` with the body's fields applied; the image size is never changed by a body.
CameraDesc camera_from_json(const std::string& body, const CameraDesc& current);

nlohmann::json camera_to_json(const CameraDesc& camera);

}  // namespace icr::view
