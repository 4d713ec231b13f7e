// The A-buffer's shading at resolve (abuffer_resolve_pass.h runs the pass): the radiance of a
// G-buffer surface, each record's premultiplied colour from its stored surface or, for a uniform
// one, from its material again, the lit fragments of several pixels shaded a vector at a time,
// and the worker's resolve scratch. Internal to the A-buffer strategy.
#pragma once

#include "abuffer_list_order.h"
#include "abuffer_storage.h"

#include "raster/lit_rows.h"
#include "raster/tile_rasterizer.h"
#include "shading/material.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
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

// A fragment the resolve composites, its premultiplied colour once shaded.
struct Composited {
    FragmentKey key;
    std::uint32_t record;
    glm::vec4 color;
};

// Whether a material's fragments are lit from a stored surface: a lit model is never uniform,
// so its fragments always store one.
inline bool litModel(const Material& m) {
    return !std::holds_alternative<UnlitMaterial>(m);
}
static_assert(!LambertMaterial::kMayBeUniform && !BlinnPhongMaterial::kMayBeUniform &&
              !PbrMaterial::kMayBeUniform);

// Whether two light sources are the same lights: the frame's set, or one cell in one slice.
inline bool sameLights(const LightSet& a, const LightSet& b) {
    return &a == &b;
}
inline bool sameLights(const LightCell& a, const LightCell& b) {
    return a.lights == b.lights && a.words == b.words;
}

// Shades the fragments the resolve collected for up to kResolveLanes pixels (their order, and
// where compositing stops, decided by their alphas alone, which the colours do not change):
// those of lit materials a vector at a time (lightRow), runs of one material under the same
// lights together, across the pixels; the others one by one (RecordShader). The colours are the
// bits RecordShader gives, fragment by fragment. lightsOf(lane, key) gives a fragment's lights.
// The fragments are visited step by step across the pixels, as the lockstep walk met them:
// neighbouring pixels' layers at one step tend to be one triangle (RecordShader's cache) and one
// material (longer runs).
template <class LightsOf>
void shadeCollected(const FrameGeometry& frame, const ABufferView& view, RecordShader& shader,
                    std::array<std::vector<Composited>, kResolveLanes>& lanes, int n,
                    const LightsOf& lightsOf) {
    using Lights = std::decay_t<decltype(lightsOf(0, FragmentKey{}))>;
    // The batch's lights: a cell by value, the frame's set by address.
    using Held = std::conditional_t<std::is_same_v<Lights, LightCell>, LightCell, const LightSet*>;
    Held held{};
    const auto heldLights = [&held]() -> const Lights& {
        if constexpr (std::is_same_v<Held, LightCell>)
            return held;
        else
            return *held;
    };
    LitRow row;
    RadianceRow radiance;
    Composited* waiting[LitRow::kCapacity];
    std::uint32_t material = 0;
    const auto flush = [&] {
        if (row.n == 0) return;
        visitMaterial(frame.materials[material], [&](const auto& m) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, UnlitMaterial>)
                lightRow(m, row, heldLights(), frame.eye, radiance);
        });
        for (int j = 0; j < row.n; ++j)
            waiting[j]->color =
                ShadedFragment{radiance.at(j), view.record(waiting[j]->record).alpha, false}
                    .premultiplied();
        row.n = 0;
    };
    std::size_t steps = 0;
    for (int i = 0; i < n; ++i) steps = std::max(steps, lanes[std::size_t(i)].size());
    for (std::size_t k = 0; k < steps; ++k)
        for (int i = 0; i < n; ++i) {
            if (k >= lanes[std::size_t(i)].size()) continue;
            Composited& f = lanes[std::size_t(i)][k];
            decltype(auto) lights = lightsOf(i, f.key);
            const std::uint32_t m = frame.triangles[view.record(f.record).triangle].materialIndex;
            if (!litModel(frame.materials[m])) {
                f.color = shader.premultiplied(f.record, lights);
                continue;
            }
            const bool same = row.n > 0 && m == material && sameLights(lights, heldLights());
            if (!same || row.n == limits::kTileSize) {
                flush();
                material = m;
                if constexpr (std::is_same_v<Held, LightCell>)
                    held = lights;
                else
                    held = &lights;
            }
            const RecordHead& head = view.record(f.record);
            const RecordSurface& s = view.recordSurface(f.record);
            row.push({s.baseColor, head.alpha, s.emissive, s.normal, s.roughness, s.metallic},
                     s.position);
            waiting[row.n - 1] = &f;
        }
    flush();
}

// A worker's resolve scratch, kept from tile to tile: the list order's, and the fragments each
// pixel of a lit frame composites.
struct ResolveScratch {
    ListOrderScratch order;
    std::array<std::vector<Composited>, kResolveLanes> composited;
    std::size_t heapBytes() const {
        std::size_t bytes = order.heapBytes();
        for (const std::vector<Composited>& v : composited) bytes += vectorBytes(v);
        return bytes;
    }
};

}  // namespace oitref::abuffer
