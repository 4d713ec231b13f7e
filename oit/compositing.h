// Compositing operators on premultiplied linear RGBA (Porter & Duff 1984; seed 002 §2.3-2.4).
// Small pure functions, header only, so that users can include this file in their own unit
// tests. A premultiplied colour c = (alpha * rgb, alpha).
//
//   over(f, b)  = f + (1 - f.a) * b              f in front of b
//   under(a, n) = a + (1 - a.a) * n              front-to-back step: n behind the accumulator a
// over is associative, and for layers L0 (nearest) ... Ln-1 the back-to-front fold
// L0 over (L1 over (... over Ln-1)) equals the front-to-back fold ((L0 under L1) under ...).
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <span>

namespace oitref::compositing {

using Rgba = glm::vec4;

inline Rgba premultiply(const Rgba& straight) {
    return {glm::vec3(straight) * straight.a, straight.a};
}

// Inverse of premultiply; a fully transparent colour has no defined hue and maps to zero.
inline Rgba unpremultiply(const Rgba& premul) {
    if (premul.a <= 0.0f) return Rgba(0.0f);
    return {glm::vec3(premul) / premul.a, premul.a};
}

inline Rgba over(const Rgba& front, const Rgba& back) {
    return front + (1.0f - front.a) * back;
}

inline Rgba under(const Rgba& accumulated, const Rgba& next) {
    return accumulated + (1.0f - accumulated.a) * next;
}

// Composites layers ordered nearest first, front to back, onto `background` (behind all).
inline Rgba compositeFrontToBack(std::span<const Rgba> nearestFirst,
                                 const Rgba& background = Rgba(0.0f)) {
    Rgba acc(0.0f);
    for (const Rgba& layer : nearestFirst) acc = under(acc, layer);
    return under(acc, background);
}

// The same layers, back to front: starts at the background and puts each nearer layer over.
inline Rgba compositeBackToFront(std::span<const Rgba> nearestFirst,
                                 const Rgba& background = Rgba(0.0f)) {
    Rgba acc = background;
    for (auto it = nearestFirst.rbegin(); it != nearestFirst.rend(); ++it) acc = over(*it, acc);
    return acc;
}

// Additive blending (seed 002 §2.4.1, eq. 2.4): glBlendFunc(GL_ONE, GL_ONE) on the straight
// fragment colour, so alpha does not scale colour. The colour saturates at 1 per channel as an
// 8-bit framebuffer does ("blending multiple fragments reaches this limit quickly"); with
// non-negative inputs min(1, a + b) stays commutative and associative. Coverage accumulates
// as with over, 1 - (1 - a_d)(1 - a_s) (glBlendFuncSeparate's alpha factors ONE,
// ONE_MINUS_SRC_ALPHA), which is also order-independent. The result is premultiplied colour
// that may exceed its alpha: light added, as in Porter-Duff "plus", not a surface.
inline Rgba additive(const Rgba& destination, const Rgba& straightSource) {
    const glm::vec3 rgb =
        glm::min(glm::vec3(destination) + glm::vec3(straightSource), glm::vec3(1.0f));
    return {rgb, destination.a + straightSource.a - destination.a * straightSource.a};
}

// Multiplicative blending (seed 002 §2.4.2, eq. 2.5): glBlendFunc(GL_ZERO, GL_SRC_COLOR), the
// destination colour scaled by the straight source colour; alpha does not take part. The
// destination's alpha is kept (alpha factors ZERO, ONE): a filter removes light, it adds no
// coverage, so the result stays valid premultiplied colour.
inline Rgba multiplicative(const Rgba& destination, const Rgba& straightSource) {
    return {glm::vec3(destination) * glm::vec3(straightSource), destination.a};
}

// Weighted blended OIT (McGuire & Bavoil 2013, eq. 6; seed 001 §3.3, eqs. 3.1-3.3): every
// transparent fragment adds its premultiplied colour times its weight w to `accum` (additive
// blending, commutative) and multiplies `revealage` (initially 1) by 1 - alpha (eq. 3.2: the
// exact transmittance, also commutative). The resolve puts the weighted average colour, with
// the exact total coverage 1 - revealage, over what lies behind. One layer gives exactly
// over(layer, behind); more layers give a weighted average instead of the ordered composite.
inline void weightedAccumulate(Rgba& accum, float& revealage, const Rgba& premultiplied,
                               float weight) {
    accum += premultiplied * weight;
    revealage *= 1.0f - premultiplied.a;
}

inline Rgba weightedResolve(const Rgba& accum, float revealage, const Rgba& behind) {
    if (!(accum.a > 0.0f)) return behind;  // no transparent fragment with weight
    const float coverage = 1.0f - revealage;
    return Rgba(glm::vec3(accum) / accum.a * coverage, coverage) + revealage * behind;
}

// Weighted sum (Meshkin 2007, "Sort-independent alpha blending", GDC): the premultiplied
// colours add up, and what lies behind shows through 1 - (sum of alphas):
//   C = sum(alpha_i c_i) + (1 - sum(alpha_i)) C_behind.
// Exact for one layer; with more it brightens, and where the alphas sum to more than 1 it
// subtracts what is behind (a negative weight): the method's artefact, kept.
inline Rgba weightedSum(const Rgba& sum, const Rgba& behind) {
    return sum + (1.0f - sum.a) * behind;
}

// Weighted average (Bavoil & Myers 2008, "Order independent transparency with dual depth
// peeling", its weighted average; VTK's default OIT pass): n fragments replaced by n copies of
// their average, colour sum(alpha_i c_i) / sum(alpha_i) and alpha sum(alpha_i) / n, composited
// exactly:
//   T = (1 - mean alpha)^n,  C = mean colour (1 - T) + T C_behind.
// Exact for one layer, and for any number of layers of one colour and one alpha.
inline Rgba weightedAverage(const Rgba& sum, std::uint32_t n, const Rgba& behind) {
    if (n == 0 || !(sum.a > 0.0f)) return behind;
    const float transmittance = std::pow(1.0f - sum.a / float(n), float(n));
    return Rgba(glm::vec3(sum) / sum.a * (1.0f - transmittance), 1.0f - transmittance) +
           transmittance * behind;
}

}  // namespace oitref::compositing
