// The ground truth: one primary ray per pixel centre, every surface along it found with
// Embree, each shaded with the same material callback as the rasterizer, sorted by the total
// depth order and composited exactly, front to back, in double (docs/reference.md).
#pragma once

#include "raster/image.h"
#include "raster/pipeline.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace oitref {

struct ReferenceOptions {
    int threads = 0;         // 0 = synchronous; n = a TBB arena of n threads
    bool allOpaque = false;  // every surface opaque, alpha ignored: the `opaque` strategy's answer
    std::optional<glm::ivec2> debugPixel;  // record that pixel's hits (ReferenceResult::debugHits)
};

// One candidate of the debug pixel, in the order Embree reported them (sorted by triangle).
struct DebugHit {
    enum class Fate { Owned, NotOwned, Duplicate, Completed };  // Completed: found near an edge
    std::uint32_t triangle = 0, drawIndex = 0, primitiveIndex = 0;
    float t = 0;  // Embree's ray parameter (0 for completed ones)
    Fate fate = Fate::Owned;
};

struct ReferenceStats {
    int width = 0, height = 0, threads = 0;
    std::uint64_t triangles = 0;  // set-up triangles traced (the rasterizer's, snapped)
    std::uint64_t rays = 0;
    std::uint64_t hits = 0;                 // as Embree reported them, duplicates included
    std::uint64_t duplicateHits = 0;        // the same triangle reported again on one ray
    std::uint64_t rejectedHits = 0;         // triangles the ray met that do not own the sample
    std::uint64_t surfaces = 0;             // shaded surfaces (owned, not discarded)
    std::uint64_t edgeSamples = 0;          // samples within a sub-pixel of a reported edge
    std::uint64_t completedSurfaces = 0;    // owners found by the fixed-point rule, not by Embree
    std::uint64_t edgeAmbiguousPixels = 0;  // pixels with a completed surface
    // Largest difference between the window depth of Embree's hit (from its distance along the
    // ray) and the rasterizer's depth plane at the same sample: an independent check of both.
    double worstDepthDifference = 0;
    double buildMs = 0, traceMs = 0, totalMs = 0;
};

struct ReferenceResult {
    Image image;  // colour; depth = nearest opaque surface; transparentCount = depth complexity
    // 1 where Embree's hits alone missed an owner of the sample (found near an edge by the
    // rasterizer's fixed-point rule over the tile's triangles; the pixel is still exact).
    std::vector<std::uint8_t> edgeAmbiguous;
    std::vector<DebugHit> debugHits;  // of options.debugPixel
    ReferenceStats stats;
};

// Throws std::invalid_argument on bad input (as the rasterizer) and EmbreeError.
ReferenceResult renderReference(const FrameInput& input, const glm::vec4& background,
                                const ReferenceOptions& options);

}  // namespace oitref
