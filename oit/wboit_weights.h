// The weight functions of weighted blended order-independent transparency (McGuire & Bavoil
// 2013, "Weighted Blended Order-Independent Transparency", JCGT 2(2); seed 001 §3.3, Fig. 3.3).
// A weight says how much a fragment's colour counts in the pixel's weighted average: nearer
// and more opaque fragments should count more. Pure functions of the fragment's view depth z
// (its distance along the view axis; |z| is used, as the paper does), its window depth d in
// [0, 1] and its alpha.
//
// Seed 001 Fig. 3.3 prints the depth terms
//   a: 100 / ((z/5)^2 + (z/200)^6)      b: 100 / ((z/10)^3 + (z/200)^6)
//   c: 100 / (z/200)^4                  d: 0.3 * 10^10 * (1 - d)^3
// and the total weight w = clamp(w_z, 0.01, 3000) + (alpha + 0.01)^4. The text prints
// min(0.01, max(3000, w_z)), which is always 0.01: the caption's "clamped between 0.01 and
// 3000" is what is meant. d is garbled ("0.3/(10^10 (1 - z_v)^3)", which would be < 1e-3 over
// the plotted range); the plot (window depth 0.992 ... 1, weights up to ~3000) fits
// 3 * 10^9 * (1 - d)^3, read as 0.3 * 10^10 with the '*' lost.
// McGuire & Bavoil's equations multiply by alpha instead of adding an alpha term:
//   (7)  alpha * clamp(10 / (1e-5 + (z/5)^2 + (z/200)^6), 1e-2, 3e3)
//   (8)  alpha * clamp(10 / (1e-5 + (z/10)^3 + (z/200)^6), 1e-2, 3e3)
//   (9)  alpha * clamp(0.03 / (1e-5 + (z/200)^4), 1e-2, 3e3)
//   (10) alpha * max(1e-2, 3e3 * (1 - d)^3)
#pragma once

#include "strategy.h"

#include <glm/glm.hpp>

#include <cmath>
#include <optional>
#include <string_view>

namespace oitref::wboit {

inline float seed001Total(float depthTerm, float alpha) {
    const float a = alpha + 0.01f;
    return glm::clamp(depthTerm, 0.01f, 3000.0f) + a * a * a * a;
}

inline float mcguireTotal(float depthTerm, float alpha) {
    return alpha * glm::clamp(depthTerm, 1e-2f, 3e3f);
}

// The weight of a fragment at view depth z (any sign), window depth d, with opacity alpha.
inline float weight(WboitWeight w, float viewDepth, float windowDepth, float alpha) {
    const float z = std::abs(viewDepth);
    const auto p = [](float x, int n) {
        float r = 1.0f;
        for (int i = 0; i < n; ++i) r *= x;
        return r;
    };
    const float far6 = p(z / 200.0f, 6);
    const float near = 1.0f - windowDepth;
    switch (w) {
    case WboitWeight::A: return seed001Total(100.0f / (p(z / 5.0f, 2) + far6), alpha);
    case WboitWeight::B: return seed001Total(100.0f / (p(z / 10.0f, 3) + far6), alpha);
    case WboitWeight::C: return seed001Total(100.0f / p(z / 200.0f, 4), alpha);
    case WboitWeight::D: return seed001Total(3e9f * p(near, 3), alpha);
    case WboitWeight::Eq7: return mcguireTotal(10.0f / (1e-5f + p(z / 5.0f, 2) + far6), alpha);
    case WboitWeight::Eq8: return mcguireTotal(10.0f / (1e-5f + p(z / 10.0f, 3) + far6), alpha);
    case WboitWeight::Eq9: return mcguireTotal(0.03f / (1e-5f + p(z / 200.0f, 4)), alpha);
    case WboitWeight::Eq10: return alpha * std::max(1e-2f, 3e3f * p(near, 3));
    }
    return 1.0f;
}

// Command-line names: a, b, c, d, eq7 ... eq10.
std::string_view weightName(WboitWeight w);
std::optional<WboitWeight> parseWeight(std::string_view name);

}  // namespace oitref::wboit
