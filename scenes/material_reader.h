// A scene file's material (docs/scene-format.md "Materials"): its model, colours, culling,
// alpha program and model parameters, read from JSON with the key at fault named.
#pragma once

#include "json_reader.h"

#include "shading/material.h"

#include <glm/glm.hpp>

#include <string>

namespace oitref {

// `viewport` (width, height in pixels) places a lens alpha's default centre.
Material readMaterial(JsonReader& r, const std::string& name, glm::vec2 viewport);

}  // namespace oitref
