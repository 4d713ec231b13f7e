// Scene parameters: named defaults that a scene declares ("parameters" in a file, a table in a
// built-in scene), overridden from the command line as NAME:key=value,key=value. In a file,
// every string value "$key" is replaced by the parameter's value before the scene is read.
#pragma once

#include "json_reader.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace oitref {

using ParameterOverrides = std::vector<std::pair<std::string, std::string>>;

// Splits "NAME:key=value,key=value" into NAME and its overrides. Throws SceneError on an item
// without '=' or an empty key.
std::pair<std::string, ParameterOverrides> splitSceneSpec(std::string_view spec);

// The defaults with the overrides applied. An override takes the type of its default (number,
// boolean, string; arrays and objects are parsed as JSON). Throws SceneError naming `where`
// and the key for an unknown key or a value of the wrong type.
Json resolveParameters(const Json& defaults, const ParameterOverrides& overrides,
                       std::string_view where);

// Replaces every string "$key" in `document` by values[key]; an unknown key is an error that
// names the key path where it occurs.
void substituteParameters(Json& document, const Json& values, std::string_view where);

}  // namespace oitref
