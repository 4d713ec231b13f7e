// JSON scene files (docs/scene-format.md): parsing, parameters, and turning the document into
// a Scene.
#pragma once

#include "scene.h"
#include "scene_parameters.h"

#include <filesystem>
#include <string>

namespace oitref {

// Throws SceneError naming the file and the key path (or line and column, for malformed JSON).
Scene readSceneFile(const std::filesystem::path& file, const ParameterOverrides& overrides);

// The file's one-line "summary", or a line saying why it cannot be read.
std::string readSceneSummary(const std::filesystem::path& file);

}  // namespace oitref
