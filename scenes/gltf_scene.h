// glTF 2.0 scenes (.gltf, .glb) as oitref scenes (docs/interop.md "glTF 2.0 scenes in"):
// meshes, node hierarchy and materials through Assimp, their textures from the JSON; the camera,
// the KHR_lights_punctual lights and extras.oitref (the exact frame an `oitref export` wrote) from
// the file's JSON.
#pragma once

#include "scene.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace oitref {

// True for the extensions glTF scenes come in.
bool isGltfPath(std::string_view path);

// Loads the file. The one parameter is `camera=N`: the file's camera N (default 0) instead of
// the first. Base-colour textures are read (gltf_textures.h). Unsupported features the frame
// can do without (other textures, extensions used but not implemented, vertex colours, skins,
// morph targets, animations, points and lines) are left out with a line in Scene::warnings; a
// required extension oitref does not implement is refused. Throws SceneError naming the file.
Scene loadGltfScene(const std::filesystem::path& file,
                    const std::vector<std::pair<std::string, std::string>>& parameters = {});

}  // namespace oitref
