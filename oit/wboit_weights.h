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

#include <glm/glm.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace oitref {

enum class WboitWeight {
    A,
    B,
    C,
    D,  // seed 001 Fig. 3.3
    Eq7,
    Eq8,
    Eq9,
    Eq10,  // McGuire & Bavoil 2013, equations (7)-(10)
};

}  // namespace oitref

namespace oitref::wboit {

// Command-line names, in the order of WboitWeight.
inline constexpr std::string_view kWeightNames[] = {"a",   "b",   "c",   "d",
                                                    "eq7", "eq8", "eq9", "eq10"};

// The arithmetic the weights are written in, so that one definition serves one fragment
// (ScalarMath, float) and a vector of them (oit/framebuffer_rows.cpp's Highway lanes) with the
// same operations in the same order: k(c) is the constant c, less(a, b) is a < b, atLeast(a, b)
// is a >= b (false for a NaN, like less), select(m, a, b) is m ? a : b, and absolute is |x|
// (clearing the sign bit).
struct ScalarMath {
    using V = float;
    static float k(float c) { return c; }
    static bool less(float a, float b) { return a < b; }
    static bool atLeast(float a, float b) { return a >= b; }
    static float select(bool m, float a, float b) { return m ? a : b; }
    static float absolute(float x) { return std::abs(x); }
};

#include "wboit_weights-inl.h"  // power, clampWeight, seed001Total, mcguireTotal, weight<W, M>

// The weight of a fragment for one float (see wboit_weights-inl.h).
template <WboitWeight W> float weight(float viewDepth, float windowDepth, float alpha) {
    return weight<W, ScalarMath>(viewDepth, windowDepth, alpha);
}

// Calls f(std::integral_constant<WboitWeight, w>()): a strategy picks the weight once per tile
// and its fragment loop is compiled for it.
template <class F> decltype(auto) withWeight(WboitWeight w, F&& f) {
    using enum WboitWeight;
    switch (w) {
    case A: return f(std::integral_constant<WboitWeight, A>());
    case B: return f(std::integral_constant<WboitWeight, B>());
    case C: return f(std::integral_constant<WboitWeight, C>());
    case D: return f(std::integral_constant<WboitWeight, D>());
    case Eq7: return f(std::integral_constant<WboitWeight, Eq7>());
    case Eq8: return f(std::integral_constant<WboitWeight, Eq8>());
    case Eq9: return f(std::integral_constant<WboitWeight, Eq9>());
    case Eq10: return f(std::integral_constant<WboitWeight, Eq10>());
    }
    throw std::logic_error("unknown WBOIT weight");
}

inline float weight(WboitWeight w, float viewDepth, float windowDepth, float alpha) {
    return withWeight(w, [&](auto c) { return weight<c.value>(viewDepth, windowDepth, alpha); });
}

inline std::string_view weightName(WboitWeight w) {
    return kWeightNames[static_cast<int>(w)];
}
std::optional<WboitWeight> parseWeight(std::string_view name);

}  // namespace oitref::wboit
