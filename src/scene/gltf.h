/*
 * gltf.h: glTF 2.0 files (.gltf with its buffers and images beside it, or one .glb) through
 * tinygltf, which parses the file and leaves images undecoded: they are read through the
 * texture path (scene/texture.h, OpenImageIO) like MTL textures.
 * The default scene's node hierarchy (matrix or translation, rotation, scale per node) places
 * each mesh's triangle primitives (strips and fans too): indices, POSITION, NORMAL (flat
 * shading where absent), TEXCOORD_0 and, where the material reads texCoord 1, TEXCOORD_1.
 * Materials map as scenes/README.md, "glTF", says (scene/pbr.h), their textures read through
 * their texCoord, KHR_texture_transform and sampler wrap modes (TextureMap, scene/texture.h); KHR_lights_punctual's point and spot lights become Scene::point_lights and the
 * first directional light Scene::sun, converted from lux and candela at 683 lm/W. What cannot be
 * expressed is named once in Scene::report.unsupported. Malformed files (a truncated .glb, views
 * or accessors past their buffers, non-finite positions, unknown required extensions) are
 * InputErrors naming the file and the object.
 */
#pragma once
#include <filesystem>
#include <string>

#include "scene/scene_desc.h"

namespace icr {

// Whether `file` is read as glTF: a .gltf or .glb extension (any case).
bool is_gltf_file(const std::filesystem::path& file);

// The description that renders `file` alone: the file as its one mesh, the camera of the
// default scene named `camera_name` (a camera's or its node's name; empty: the first camera met),
// its aspect ratio kept in SceneDesc::aspect, and default render settings.
SceneDesc gltf_scene_desc(const std::filesystem::path& file, const std::string& camera_name);

}  // namespace icr
