// Loading scenes: JSON scene files (docs/scene-format.md), built-in scenes with parameters,
// and the catalogue of scene files under scenes/.
#pragma once

#include "scene.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

// The scene the project renders when none is named (docs/scene-format.md "Built-in scenes": planes,
// N = 16, alpha 0.5, b2f).
inline constexpr std::string_view kDefaultScene = "planes";

// Loads a scene from a spec, which is one of
//   - a path to a .json scene file;
//   - NAME or NAME:key=value,key=value, where NAME is a built-in scene (planes, ...) or the stem
//     of a file in the scene directory (scenes/NAME.json), and the keys set its parameters.
// Throws SceneError with a message naming the file or scene and the key or item at fault.
Scene loadScene(std::string_view spec);

// Whether a spec (or its part before a ':') is taken for a file: it holds a '/' or ends in
// .json, .gltf or .glb. Anything else is a built-in or catalogue scene's name.
bool namesSceneFile(std::string_view name);

// Loads a JSON scene file; `parameters` override the file's "parameters" defaults.
Scene loadSceneFile(const std::filesystem::path& file,
                    const std::vector<std::pair<std::string, std::string>>& parameters = {});

struct SceneListing {
    std::string name;
    std::string summary;  // one line
};

// Built-in scenes first, then the scene files of the scene directory, sorted by name.
std::vector<SceneListing> listScenes();

// Where scene files are looked up: $OITREF_SCENE_DIR if set, else the source tree's scenes/
// if it still exists (so a build never reads an older installed copy), else the installed
// share directory.
std::filesystem::path sceneDirectory();

}  // namespace oitref
