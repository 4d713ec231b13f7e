// Writes a generated test scene as a scene file (docs/scene-format.md), so that a failing
// property-test case can be reproduced with the command line: explicit camera matrices, inline
// meshes with their texture coordinates, inline unlit or Lambert materials with a constant
// alpha program, alpha modes and 8-bit base-colour textures (written as PNG files beside the
// scene), ambient and point lights. Floats are written with enough digits to read back the same
// bits.
#pragma once

#include "scenes/scene.h"

#include <filesystem>
#include <string>

namespace oitref::test {

// Writes the scene file and its textures (FILE-STEM.textureN.png). Throws std::invalid_argument
// for what the writer does not cover.
void writeSceneFile(const Scene& scene, const std::string& summary,
                    const std::filesystem::path& file);

}  // namespace oitref::test
