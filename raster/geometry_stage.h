// Primitive assembly, clipping and setup of every triangle of a frame, in parallel, with the
// output in submission order (draw index, then primitive index): the order the tiles replay.
#pragma once

#include "counters.h"
#include "triangle_setup.h"
#include "vertex_stage.h"

#include "shading/material.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace oitref {

class Executor;

struct GeometryCounters {
    std::uint64_t trianglesIn = 0;
    std::uint64_t clipped = 0;          // needed clipping against near/far/guard band
    std::uint64_t culled = 0;           // back- or front-face culling
    std::uint64_t degenerate = 0;       // zero area after snapping, or fully clipped
    std::uint64_t outsideViewport = 0;  // no pixel centre inside the bounding box
    std::uint64_t nonFinite = 0;        // NaN or infinite clip coordinates
    std::uint64_t emitted = 0;          // set-up triangles handed to binning

    // The stats JSON's "triangles" object.
    static constexpr auto fields() {
        using F = CounterField<GeometryCounters>;
        return std::array{F{"in", &GeometryCounters::trianglesIn},
                          F{"clipped", &GeometryCounters::clipped},
                          F{"culled", &GeometryCounters::culled},
                          F{"degenerate", &GeometryCounters::degenerate},
                          F{"outside_viewport", &GeometryCounters::outsideViewport},
                          F{"non_finite", &GeometryCounters::nonFinite},
                          F{"set_up", &GeometryCounters::emitted}};
    }
    GeometryCounters& operator+=(const GeometryCounters& o) {
        addCounters(*this, o);
        return *this;
    }
};

// A fixed-size run of one draw's triangles, set up by one task.
struct GeometryChunk {
    std::uint32_t draw = 0;
    std::size_t firstTriangle = 0, endTriangle = 0;
    std::vector<SetupTriangle> out;
    GeometryCounters counters;
    std::size_t offset = 0;  // where `out` goes in the frame's triangles
};

// Sets up the triangles of all draws into `result`, in submission order. vertices[d] are draw
// d's shaded vertices. `chunks` is working memory, kept by the caller between frames.
void runGeometryStage(std::span<const Draw> draws,
                      const std::vector<std::vector<ClipVertex>>& vertices,
                      std::span<const Material> materials, int width, int height,
                      const Executor& executor, std::vector<GeometryChunk>& chunks,
                      std::vector<SetupTriangle>& result, GeometryCounters& counters);

}  // namespace oitref
