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

// x^N by squaring, unrolled at compile time: a short chain of multiplications, and straight-line
// code that the compiler vectorizes over a batch of fragments.
template <int N> constexpr float power(float x) {
    if constexpr (N == 0)
        return 1.0f;
    else if constexpr (N % 2 == 1)
        return x * power<N - 1>(x);
    else
        return power<N / 2>(x * x);
}

// min and max written as selects, without branches.
inline float clampWeight(float x, float lo, float hi) {
    const float low = x < lo ? lo : x;
    return low > hi ? hi : low;
}

inline float seed001Total(float depthTerm, float alpha) {
    const float a = alpha + 0.01f;
    return clampWeight(depthTerm, 0.01f, 3000.0f) + a * a * a * a;
}

inline float mcguireTotal(float depthTerm, float alpha) {
    return alpha * clampWeight(depthTerm, 1e-2f, 3e3f);
}

// The weight of a fragment at view depth z (any sign), window depth d, with opacity alpha.
// Divisions by the constants are multiplications by their reciprocals: the weights are a
// heuristic, and a division per term was most of the time of a WBOIT frame.
template <WboitWeight W> float weight(float viewDepth, float windowDepth, float alpha) {
    const float z = std::abs(viewDepth);
    const float near = 1.0f - windowDepth;
    if constexpr (W == WboitWeight::A)
        return seed001Total(100.0f / (power<2>(z * 0.2f) + power<6>(z * 0.005f)), alpha);
    else if constexpr (W == WboitWeight::B)
        return seed001Total(100.0f / (power<3>(z * 0.1f) + power<6>(z * 0.005f)), alpha);
    else if constexpr (W == WboitWeight::C)
        return seed001Total(100.0f / power<4>(z * 0.005f), alpha);
    else if constexpr (W == WboitWeight::D)
        return seed001Total(3e9f * power<3>(near), alpha);
    else if constexpr (W == WboitWeight::Eq7)
        return mcguireTotal(10.0f / (1e-5f + power<2>(z * 0.2f) + power<6>(z * 0.005f)), alpha);
    else if constexpr (W == WboitWeight::Eq8)
        return mcguireTotal(10.0f / (1e-5f + power<3>(z * 0.1f) + power<6>(z * 0.005f)), alpha);
    else if constexpr (W == WboitWeight::Eq9)
        return mcguireTotal(0.03f / (1e-5f + power<4>(z * 0.005f)), alpha);
    else {
        const float t = 3e3f * power<3>(near);
        return alpha * (!(t >= 1e-2f) ? 1e-2f : t);  // max(1e-2, t), 1e-2 for NaN
    }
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
