// The JSON stats file written beside each image, and the build facts it records.
#pragma once

#include "oit/renderer.h"
#include "reference/reference_renderer.h"

#include <nlohmann/json.hpp>

#include <string>

namespace oitref {

struct RenderLabel {
    std::string scene;  // the scene spec as given
    int frame = 0;
    int frameCount = 1;
};

nlohmann::json statsJson(const RenderLabel& label, const RenderStats& stats);
nlohmann::json referenceStatsJson(const RenderLabel& label, const ReferenceStats& stats);

// Version, build type and compiler of this binary.
nlohmann::json buildJson();

}  // namespace oitref
