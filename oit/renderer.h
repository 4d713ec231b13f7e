// Renders one frame with one strategy: the raster pipeline's geometry stages, then the
// strategy as the tile program. This is the library's entry point for a render.
#pragma once

#include "strategy.h"

#include "raster/image.h"
#include "raster/pipeline.h"

#include <string>

namespace oitref {

struct RenderOptions {
    int threads = 0;  // 0 = synchronous single-thread path; n >= 1 = a TBB arena of n threads
};

struct RenderStats {
    std::string strategy;
    int width = 0, height = 0;
    int threads = 0;
    GeometryCounters geometry;
    RasterCounters raster;
    PipelineTimings timings;
    double totalMs = 0;
    std::size_t strategyBufferBytes = 0;
};

struct RenderResult {
    Image image;
    RenderStats stats;
};

// `background` is premultiplied linear RGBA. Throws std::invalid_argument on bad input.
// Renders into `image`, which is resized if needed; reusing one image across renders saves
// its allocation.
RenderStats render(const FrameInput& input, const glm::vec4& background, Strategy& strategy,
                   const RenderOptions& options, Image& image);
RenderStats render(const FrameInput& input, const glm::vec4& background,
                   std::string_view strategyId, const RenderOptions& options, Image& image);

// The same into a new image, with the strategy looked up in the registry by id.
RenderResult render(const FrameInput& input, const glm::vec4& background,
                    std::string_view strategyId, const RenderOptions& options);

}  // namespace oitref
