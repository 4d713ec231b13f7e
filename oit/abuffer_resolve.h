// The A-buffer's shade-compositing helpers (abuffer_strategy.cpp's ABufferStrategy runs the
// pass): the radiance of a G-buffer surface, each record's premultiplied colour from its stored
// surface or, for a uniform one, from its material again, and the post-sort array's entries.
// Internal to the A-buffer strategy: included by abuffer_strategy.cpp only.
#pragma once

#include "abuffer_storage.h"

#include "raster/tile_rasterizer.h"
#include "shading/material.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace oitref::abuffer {

// The radiance leaving a G-buffer surface under `lights` (the LightSet, or a light-grid
// cell's): light evaluation deferred to resolve.
template <class Lights>
[[gnu::always_inline]] inline glm::vec3 radiance(const FrameGeometry& frame, const StoredSurface& s,
                                                 const Lights& lights) {
    const Material& material = frame.materials[frame.triangles[s.triangle].materialIndex];
    return visitMaterial(material, [&](const auto& m) {
        return evaluateLighting(m, s.surface, s.position, lights, frame.eye);
    });
}

// The premultiplied colours of a resolve's records under `lights` (as radiance()). A surface
// that is the same over its triangle is evaluated again from the material (RecordHead), as the
// rasterizer evaluated it: from no fragment input, and lit at the position the rasterizer gave
// it, none. Its colour then depends on the triangle alone (the material's kMayBeUniform
// promise), and is kept for the next record: lists walked in lockstep meet one triangle in
// neighbouring pixels, one record after the other.
class RecordShader {
public:
    RecordShader(const FrameGeometry& frame, const ABufferView& view)
        : frame_(frame), view_(view) {}

    template <class Lights>
    [[gnu::always_inline]] glm::vec4 premultiplied(std::uint32_t r, const Lights& lights) {
        const RecordHead& head = view_.record(r);
        if (head.triangle == cachedTriangle_) return cached_;
        const Material& material = frame_.materials[frame_.triangles[head.triangle].materialIndex];
        return visitMaterial(material, [&](const auto& m) {
            // Only a model that declares kMayBeUniform can have uniform surfaces
            // (readsAttributes), and its radiance ignores the lights, which the cache's key
            // leaves out.
            if constexpr (std::decay_t<decltype(m)>::kMayBeUniform) {
                if (!readsAttributes(m)) {
                    const glm::vec3 c = evaluateLighting(m, evaluateSurface(m, FragmentInput{}),
                                                         glm::vec3(0.0f), lights, frame_.eye);
                    cachedTriangle_ = head.triangle;
                    cached_ = ShadedFragment{c, head.alpha, false}.premultiplied();
                    return cached_;
                }
            }
            const RecordSurface& s = view_.recordSurface(r);
            const Surface surface{s.baseColor, head.alpha,  s.emissive,
                                  s.normal,    s.roughness, s.metallic};
            const glm::vec3 c = evaluateLighting(m, surface, s.position, lights, frame_.eye);
            return ShadedFragment{c, head.alpha, false}.premultiplied();
        });
    }

private:
    const FrameGeometry& frame_;
    const ABufferView& view_;
    std::uint32_t cachedTriangle_ = ~std::uint32_t{0};  // no frame has 2^32 triangles
    glm::vec4 cached_{0.0f};
};

// A fragment of a pixel's list, in the order the resolve composites.
struct Entry {
    FragmentKey key;
    std::uint32_t record;
    bool operator<(const Entry& o) const { return key < o.key; }
};

// A worker's resolve scratch, kept from tile to tile: a list's entries, and the heads of its
// sorted chunks (PostMerge16).
struct ResolveScratch {
    std::vector<Entry> entries;
    std::vector<std::pair<Entry, std::size_t>> heads;  // (head, its index in entries)
    std::size_t heapBytes() const { return vectorBytes(entries, heads); }
};

void insertionSort(Entry* first, Entry* last) {
    for (Entry* i = first + 1; i < last; ++i) {
        const Entry e = *i;
        Entry* j = i;
        for (; j > first && e < *(j - 1); --j) *j = *(j - 1);
        *j = e;
    }
}

}  // namespace oitref::abuffer
