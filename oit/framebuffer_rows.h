// The SIMD row kernels of the strategies that render into a tile's framebuffer targets: the
// depth test and the blend (over, add, multiply, opaque write, count) of a run of fragments of
// one row of a uniform triangle (one colour for all of them), peeling's nearest-layer test, and
// WBOIT's accumulation, nearest-depth and resolve rows, several pixels per instruction. They
// share one file because each is compiled once per SIMD target by the same self-inclusion. Written
// with Google Highway and compiled for every x86 target it has (scalar emulation, SSSE3, SSE4,
// AVX2, AVX-512), the best one this CPU runs chosen at the first call (docs/pipeline.md "SIMD").
// Each lane does the scalar code's operations in the same order (no fused multiply-add), so every
// target gives the scalar path's bits (a NaN's sign and payload excepted: which NaN operand a sum
// passes on is the compiler's choice).
#pragma once

#include "oit/wboit_weights.h"
#include "raster/row_plane.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace oitref {

// What a row does to the pixels whose depth test passes.
enum class RowOp {
    Count,           // nothing: the fragments are only counted
    Opaque,          // colour = (source.rgb, 1), depth key = the fragment's
    Over,            // colour = source + (1 - source.a) colour (source premultiplied)
    Additive,        // compositing::additive (source straight)
    Multiplicative,  // compositing::multiplicative (source straight)
};

// A tile's targets at the row's first fragment: colour channels, transparent-fragment counts
// and depth keys, each array with at least limits::kSimdPad lanes after the row's last pixel.
struct RowTargets {
    float *r, *g, *b, *a;
    std::uint32_t* transparentCount;
    float* keyDepth;
    std::uint32_t *keyDraw, *keyPrimitive;
};

// n fragments at neighbouring pixels, the pixels lo ... lo + n - 1 of `plane`'s row, whose
// window depths the kernel computes as RowPlane does; one draw and primitive index, one colour.
struct RowFragments {
    RowPlane plane;
    int lo, n;
    std::uint32_t drawIndex, primitiveIndex;
    glm::vec4 source;
    // The blends: also write the fragment's depth key (depth-sorted modes); Opaque always does.
    bool writeKeys;
};

// Tests each fragment against the key stored at its pixel (precedesWithoutBranches: depth, then
// draw, then primitive index), applies `op` to those that pass (the blends add 1 to their pixel's
// transparent count), and returns how many passed.
int blendRow(RowOp op, const RowTargets& targets, const RowFragments& fragments);

// A peeling pass's state at the row's first fragment (oit/peel.h): the layer peeled before, the
// nearest candidate so far, and the triangle whose uniform colour the candidate has.
struct PeelRowTargets {
    const float* peeledDepth;
    const std::uint32_t *peeledDraw, *peeledPrimitive;
    float* nearestDepth;
    std::uint32_t *nearestDraw, *nearestPrimitive;
    std::uint32_t* layerTriangle;
};

// The two depth tests of depth peeling per fragment: behind the peeled layer and in front of the
// nearest candidate. With `keep`, a fragment that passes becomes the candidate (its key, and
// `triangle` as its layer's triangle). Returns how many passed.
int peelRow(const PeelRowTargets& targets, const RowFragments& fragments, std::uint32_t triangle,
            bool keep);

// Weighted blended OIT's accumulation (oit/wboit.h) at the row's first fragment: the opaque
// depth keys it tests against, the accumulated colour and revealage, the transparent count,
// and, for wboit-prepass, the nearest transparent surface's window and view depth.
struct WboitRowTargets {
    const float* keyDepth;
    const std::uint32_t *keyDraw, *keyPrimitive;
    float *accumR, *accumG, *accumB, *accumA, *revealage;
    std::uint32_t* transparentCount;
    float *nearestWindow, *nearestView;
};

// What the weights read of the triangle (perspectiveWeights, interpolateViewDepth).
struct WboitRowTriangle {
    float invW[3], viewDepth[3];
};

// The depth test against the opaque keys, then weightedAccumulate of fragments.source
// (premultiplied) with wboit::weight<weight>, at the fragment's view and window depth or, with
// `relative`, at their differences from the nearest surface's. Returns how many passed.
int wboitRow(const WboitRowTargets& targets, const RowFragments& fragments,
             const WboitRowTriangle& triangle, WboitWeight weight, bool relative);

// wboit-prepass's pre-pass: the tests of a fragment in front of the opaque key and nearer than
// targets.nearestWindow; with `keep`, one that passes becomes the nearest (its window and view
// depth). The accumulation's pointers of `targets` are not used. Returns how many passed.
int nearestRow(const WboitRowTargets& targets, const RowFragments& fragments,
               const WboitRowTriangle& triangle, bool keep);

// WBOIT's resolve of pixels 0 ... n - 1: colour = compositing::weightedResolve(accum,
// revealage, colour), the colour's channels in place.
void wboitResolveRow(const WboitRowTargets& targets, float* r, float* g, float* b, float* a, int n);

}  // namespace oitref
