// Deep images: every pixel's list of surfaces, as OpenEXR deep scanline files through
// OpenImageIO's deep data (docs/interop.md "Deep EXR"). oitref writes the ground truth's lists
// (`reference --deep`), composites a deep file exactly (`composite`), and compares another
// renderer's lists with the truth's (`validate --image FILE.exr`, deep_compare.h).
#pragma once

#include "raster/image.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace oitref {

struct ReferenceResult;
struct Draw;
struct DeepFrame;

// A sample: premultiplied colour and alpha, a depth range (a surface has Z = ZBack) and, where
// the file has them, the surface's draw index, primitive index and object id.
struct DeepSample {
    glm::vec4 color{0.0f};
    float z = 0.0f, zBack = 0.0f;
    std::uint32_t drawIndex = kNoId, primitiveId = kNoId, objectId = kNoId;
    static constexpr std::uint32_t kNoId = std::numeric_limits<std::uint32_t>::max();
};

struct DeepImage {
    std::filesystem::path file;
    int width = 0, height = 0;
    std::vector<std::uint32_t> first;  // pixel i's samples are [first[i], first[i + 1])
    std::vector<DeepSample> samples;
    bool hasDrawIds = false;    // drawIndex and primitiveId channels
    bool hasObjectIds = false;  // objectId and primitiveId channels

    std::size_t pixels() const { return std::size_t(width) * std::size_t(height); }
    std::span<const DeepSample> at(std::size_t pixel) const {
        return {samples.data() + first[pixel], first[pixel + 1] - first[pixel]};
    }
};

// The ground truth's surfaces (recorded with ReferenceOptions::recordSurfaces), nearest first,
// every one of them (those behind an opaque one too), Z = ZBack = the window depth; then, where
// the background is not zero, the background as a last sample at Z = ZBack = 2 (beyond every
// window depth) with no ids. Flattening it gives the reference's image.
DeepImage referenceDeepImage(const ReferenceResult& truth, const std::vector<Draw>& draws,
                             const glm::vec4& background);

// Recorded surfaces (a strategy's, render --deep; or the truth's) with Z = ZBack = the window
// depth, and the background sample appended where the background is not zero.
DeepImage deepImageOf(const DeepFrame& frame, int width, int height, const glm::vec4& background);

// Writes R, G, B, A, Z, ZBack (float) and drawIndex, primitiveId, objectId (uint), atomically.
void writeDeepExr(const std::filesystem::path& file, const DeepImage& image);

// Reads a deep EXR: R, G, B, A by name (A required), Z (required) and ZBack (Z if absent), the
// id channels where present. Throws SceneError (scenes/image_file.h) for a file that is missing,
// not an image oitref reads or damaged, InputError for one that is not deep or lacks those
// channels.
DeepImage readDeepExr(const std::filesystem::path& file);

// Whether `file` is a deep image; throws SceneError, as ImageFile does (scenes/image_file.h),
// for a file that is missing or not an image oitref reads.
bool isDeepImage(const std::filesystem::path& file);

// Composites every pixel's samples front to back in double precision, as `over`: samples must
// be in order (Z non-decreasing) and must not overlap (Z <= ZBack <= the next sample's Z);
// throws InputError naming the first pixel and sample that are not. The image's depth is the
// Z of the first sample of alpha >= 1 (1 where none is), its transparentCount the samples in
// front of it.
Image compositeDeep(const DeepImage& image);

}  // namespace oitref
