// Texture sampling of a row of fragments at once: shading/texture.h's OpImageSampleImplicitLod
// over Highway's vectors (texture_rows.cpp), for the rasterizer's batches of textured fragments
// (shaded_batch.h). Each fragment gets the bits sample() gives it, at every SIMD target
// (tested): the same float operations in the same order, the LOD's log2 lane by lane as
// std::log2, the wrap and texel addresses in exact integer arithmetic. A vector holding a
// coordinate too large for that arithmetic, or not finite, runs the scalar sample() lane by lane.
#pragma once

#include "limits.h"

#include "shading/material.h"
#include "shading/texture.h"

#include <glm/glm.hpp>

namespace oitref {

// What sampling one texture reads of a row's fragments, one array per value: the coordinates
// (s, t) after the texture's transform and their implicit derivatives across the quad
// (TextureSlot::coordinates). Fragment j < n is what set(j, ...) stored; the arrays hold a
// vector more than a tile's row.
struct TexelRequestRow {
    static constexpr int kCapacity = limits::kTileSize + limits::kSimdPad;
    float s[kCapacity], t[kCapacity];
    float dsdx[kCapacity], dtdx[kCapacity], dsdy[kCapacity], dtdy[kCapacity];
    int n = 0;

    void set(int j, const TextureCoordinates& c) {
        s[j] = c.st.x, t[j] = c.st.y;
        dsdx[j] = c.dSTdx.x, dtdx[j] = c.dSTdx.y;
        dsdy[j] = c.dSTdy.x, dtdy[j] = c.dSTdy.y;
    }
};

// The filtered RGBA of each of a TexelRequestRow's fragments.
struct TexelRow {
    float r[TexelRequestRow::kCapacity], g[TexelRequestRow::kCapacity];
    float b[TexelRequestRow::kCapacity], a[TexelRequestRow::kCapacity];

    glm::vec4 at(int j) const { return {r[j], g[j], b[j], a[j]}; }
};

// sample(texture, sampler, (s, t), (dsdx, dtdx), (dsdy, dtdy)) for each fragment j < row.n, into
// `out`. The last vector runs past the n fragments: `row`'s arrays are zeroed there first, hence
// not const, and `out` is written there too.
void sampleRow(const Texture& texture, const Sampler& sampler, TexelRequestRow& row, TexelRow& out);

}  // namespace oitref
