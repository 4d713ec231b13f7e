// Writes a generated test scene as a scene file (docs/scene-format.md), so that a failing
// property-test case can be reproduced with the command line: explicit camera matrices, inline
// meshes, inline unlit or Lambert materials with constant alpha, ambient and point lights.
// Floats are written with enough digits to read back the same bits.
#pragma once

#include "scenes/scene.h"

#include <filesystem>
#include <string>

namespace oitref::test {

// The scene file's text. Throws std::invalid_argument for what the writer does not cover.
std::string sceneFileText(const Scene& scene, const std::string& summary);

void writeSceneFile(const Scene& scene, const std::string& summary,
                    const std::filesystem::path& file);

}  // namespace oitref::test
