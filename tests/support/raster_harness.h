// Runs the raster pipeline on hand-made geometry and records, per pixel, how often it was
// covered and the last fragment's inputs: the test primitive for coverage and interpolation.
#pragma once

#include "raster/executor.h"
#include "raster/pipeline.h"

#include <glm/glm.hpp>

#include <vector>

namespace oitref::test {

struct CoverageResult {
    int width = 0, height = 0;
    std::vector<int> count;           // fragments per pixel
    std::vector<FragmentInput> last;  // inputs of the last fragment at each pixel
    GeometryCounters geometry;
    RasterCounters raster;

    int at(int x, int y) const { return count[std::size_t(y) * width + x]; }
    const FragmentInput& input(int x, int y) const { return last[std::size_t(y) * width + x]; }
};

// Rasterizes the frame and counts every fragment the material did not discard.
CoverageResult rasterizeCoverage(const FrameInput& input, int threads = 0);

// A view whose clip space is NDC (identity matrices) at the given size, and the NDC position
// of a window-space point (pixels, y down), so tests can place vertices in pixels exactly.
View identityView(int width, int height);
glm::vec3 ndcFromWindow(const View& view, double x, double y, double z = 0.0);

// One draw of an unlit, two-sided material: the whole frame input for simple cases.
struct SimpleFrame {
    Mesh mesh;
    mutable std::vector<Draw> draws;  // rebuilt by input(), so a moved frame stays valid
    std::vector<Material> materials;
    LightSet lights;
    View view;

    FrameInput input() const;  // one draw of `mesh` with material 0
};
SimpleFrame simpleFrame(const View& view, std::vector<glm::vec3> positions,
                        std::vector<std::uint32_t> indices, CullMode cull = CullMode::None);

}  // namespace oitref::test
