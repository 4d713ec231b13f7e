// Scenes built in C++, with no file: one table of name, summary, parameter defaults and build
// function, so that a new built-in scene is one function and one row.
#pragma once

#include "json_reader.h"
#include "scene.h"

#include <span>
#include <string_view>

namespace oitref {

struct BuiltinScene {
    std::string_view name;
    std::string_view summary;
    Json (*defaults)();
    // `parameters` are the defaults with the command line's overrides applied.
    Scene (*build)(JsonReader& parameters);
};

std::span<const BuiltinScene> builtinScenes();
const BuiltinScene* findBuiltinScene(std::string_view name);

}  // namespace oitref
