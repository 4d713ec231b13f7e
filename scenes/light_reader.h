// A scene file's `lights` (docs/scene-format.md "Lights"): ambient, point, spot and
// directional lights, read from JSON with the key at fault named.
#pragma once

#include "json_reader.h"

#include "shading/lights.h"

namespace oitref {

// Adds the lights `r` describes to `lights` (and sets its ambient term).
void readLights(JsonReader& r, LightSet& lights);

}  // namespace oitref
