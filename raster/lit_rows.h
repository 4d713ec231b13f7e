// Light evaluation of a row of fragments at once: the formulas of shading/lighting-inl.h over
// Highway's vectors (lit_rows.cpp), for the rasterizer's lit rows (shaded_batch.h). Each
// fragment gets the bits evaluateLighting gives it, at every SIMD target (tested). The lights are
// a LightSet's, all of them, where a fragment is lit as it is rasterized, or one light-grid
// cell's (one depth slice's) for all the row's fragments, where the A-buffer lights at resolve.
#pragma once

#include "limits.h"

#include "shading/light_grid.h"
#include "shading/lights.h"
#include "shading/material.h"

#include <glm/glm.hpp>

namespace oitref {

// The fragments of a row as light evaluation reads them, one array per value (structure of
// arrays) so that a vector loads a value of neighbouring fragments. Fragment j < n is what
// set(j, ...) stored; the arrays hold a vector more than a tile's row.
struct LitRow {
    static constexpr int kCapacity = limits::kTileSize + limits::kSimdPad;
    float px[kCapacity], py[kCapacity], pz[kCapacity];  // world position
    float nx[kCapacity], ny[kCapacity], nz[kCapacity];  // Surface::normal
    float baseR[kCapacity], baseG[kCapacity], baseB[kCapacity];
    float emissiveR[kCapacity], emissiveG[kCapacity], emissiveB[kCapacity];
    float roughness[kCapacity], metallic[kCapacity];
    int n = 0;

    void push(const Surface& s, const glm::vec3& position) {
        px[n] = position.x, py[n] = position.y, pz[n] = position.z;
        nx[n] = s.normal.x, ny[n] = s.normal.y, nz[n] = s.normal.z;
        baseR[n] = s.baseColor.x, baseG[n] = s.baseColor.y, baseB[n] = s.baseColor.z;
        emissiveR[n] = s.emissive.x, emissiveG[n] = s.emissive.y, emissiveB[n] = s.emissive.z;
        roughness[n] = s.roughness, metallic[n] = s.metallic;
        ++n;
    }
};

// The radiance of each of a LitRow's fragments.
struct RadianceRow {
    float r[LitRow::kCapacity], g[LitRow::kCapacity], b[LitRow::kCapacity];

    glm::vec3 at(int j) const { return {r[j], g[j], b[j]}; }
};

// evaluateLighting(m, surface j, position j, lights, eye) for each fragment j of `row`, into
// `out`. The last vector runs past the n fragments: `row`'s arrays are zeroed there first (so
// that no lane computes on what they held before), hence not const, and `out` is written there
// too.
void lightRow(const LambertMaterial& m, LitRow& row, const LightSet& lights, const glm::vec3& eye,
              RadianceRow& out);
void lightRow(const BlinnPhongMaterial& m, LitRow& row, const LightSet& lights,
              const glm::vec3& eye, RadianceRow& out);
void lightRow(const PbrMaterial& m, LitRow& row, const LightSet& lights, const glm::vec3& eye,
              RadianceRow& out);
// The same under one light-grid cell's lights (LightCell, in its slice).
void lightRow(const LambertMaterial& m, LitRow& row, const LightCell& cell, const glm::vec3& eye,
              RadianceRow& out);
void lightRow(const BlinnPhongMaterial& m, LitRow& row, const LightCell& cell, const glm::vec3& eye,
              RadianceRow& out);
void lightRow(const PbrMaterial& m, LitRow& row, const LightCell& cell, const glm::vec3& eye,
              RadianceRow& out);

}  // namespace oitref
