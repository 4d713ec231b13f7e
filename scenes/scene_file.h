// JSON scene files (docs/scene-format.md): parsing, parameters, and turning the document into
// a Scene.
#pragma once

#include "scene.h"
#include "scene_parameters.h"

#include <filesystem>
#include <string>

namespace oitref {

// Where the mesh files a scene file names may lie, and of which formats: beside it, under the
// rule of input_file.h, of the formats oitref checks (assimp_file.h); or anywhere and of any
// format Assimp reads, for the files of the scene directory (oitref's catalogue, or the folder
// $OITREF_SCENE_DIR names), which are not other people's: the catalogue's engine names
// Debian's Assimp samples, its three-objects their COLLADA teapot.
enum class MeshReferences { Contained, Anywhere };

// Throws SceneError naming the file and the key path (or line and column, for malformed JSON).
Scene readSceneFile(const std::filesystem::path& file, const ParameterOverrides& overrides,
                    MeshReferences references = MeshReferences::Contained);

// The file's one-line "summary", or a line saying why it cannot be read.
std::string readSceneSummary(const std::filesystem::path& file);

}  // namespace oitref
