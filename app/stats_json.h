// The JSON stats file written beside each image (the build facts it records are build_info.h's).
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

}  // namespace oitref
