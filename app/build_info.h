// The facts of this build that every stats file and results document records, so that the
// results of two builds are told apart: version, build type, compiler, -march and build id.
#pragma once

#include <nlohmann/json.hpp>

namespace oitref {

// Version, build type and compiler of this binary.
nlohmann::json buildJson();

}  // namespace oitref
