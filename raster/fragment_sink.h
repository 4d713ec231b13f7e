// The contract between the rasterizer and a strategy: what a fragment sink is given (Fragment,
// UniformSpan, the frame's geometry) and what it provides, as concepts: the required parts
// (FragmentSink) and the optional ones the rasterizer uses where a sink has them (SpanSink,
// RowSink, CullingSink, LightingSink). The traversal that calls them is tile_rasterizer.h; no
// part is a virtual call, each is resolved when the traversal is instantiated for the sink.
//
// `local` indexes the tile's pixels row by row with a stride of limits::kTileSize. test() may
// depend on nothing that write() changes but pixel `local`'s state: the rasterizer tests a row's
// fragments before it writes any run of them, and a triangle's fragments over several rows before
// it writes them (shaded_batch.h).
#pragma once

#include "depth_order.h"
#include "row_plane.h"
#include "triangle_setup.h"

#include "shading/material.h"

#include <concepts>
#include <cstdint>
#include <span>

namespace oitref {

class LightGrid;

// Everything the tiles of one frame read.
struct FrameGeometry {
    std::span<const SetupTriangle> triangles;
    std::span<const Material> materials;
    const LightSet* lights = nullptr;
    glm::vec3 eye{0.0f};
    // The light-culling pass's grid (seed 000 §4.3), when the frame has one: a strategy that
    // shades at resolve lights each fragment with its cell's lights.
    const LightGrid* lightGrid = nullptr;
};

// One shaded fragment as a sink sees it: inputs and surface, with light evaluation on demand,
// so that an opaque pass rejects transparent surfaces before lighting them and a deferred
// strategy can store the surface and light it at resolve. It refers to the rasterizer's
// per-pixel state and is valid only during write(): a sink that keeps anything copies it.
template <class M> struct Fragment {
    const FragmentInput& input;
    const Surface& surface;
    const M& material;
    const FrameGeometry& frame;
    // Index of the set-up triangle in frame.triangles. Set-up triangles are in submission
    // order, so (depth, triangle) orders samples as DepthKey does: two set-up triangles of one
    // clipped primitive never own the same sample.
    std::uint32_t triangle;
    // The surface is the same at every fragment of the triangle (the material reads no fragment
    // input): a sink that stores it may store the triangle instead.
    bool uniformSurface;
    // Screen-space barycentrics of vertices 1 and 2 (interpolateAttributes' l1, l2).
    float l1, l2;
    // The radiance, where the rasterizer lit the fragment in a row (LightingSink).
    const glm::vec3* lit = nullptr;

    bool opaque() const { return surface.alpha >= 1.0f; }
    // The view depth also where the material reads no attributes (input.viewDepth is then not
    // set): interpolated on demand, with the bits interpolateAttributes gives it.
    float viewDepth() const {
        return uniformSurface ? interpolateViewDepth(frame.triangles[triangle], l1, l2)
                              : input.viewDepth;
    }
    glm::vec3 radiance() const {
        return lit != nullptr ? *lit
                              : evaluateLighting(material, surface, input.worldPosition,
                                                 *frame.lights, frame.eye);
    }
    ShadedFragment shaded() const { return {radiance(), surface.alpha, false}; }
};

// A run of fragments of one row of a triangle whose material reads no fragment input: the same
// surface and shaded colour at each (uniformShading), not discarded. Fragment k (lo <= k <= hi)
// lies at tile pixel local + k, at window depth depth[k] and screen-space barycentrics l1[k],
// l2[k], which `plane` gives too. A RowSink's writeRow gets only `plane`: depth, l1 and l2 are
// not filled for it.
struct UniformSpan {
    const SetupTriangle& triangle;
    std::uint32_t index;     // of the triangle in FrameGeometry::triangles
    const Surface& surface;  // the material's, before lighting: for a sink that shades later
    const ShadedFragment& shaded;
    std::uint32_t drawIndex, primitiveIndex;
    int local, lo, hi;
    const float *depth, *l1, *l2;
    RowPlane plane;

    DepthKey key(int k) const { return {depth[k], drawIndex, primitiveIndex}; }
    int size() const { return hi - lo + 1; }
    // Stores the run's keys at their pixels of `keys`.
    template <class Keys> void storeKeys(Keys& keys) const {
        keys.assign(std::size_t(local + lo), std::size_t(size()), depth + lo, drawIndex,
                    primitiveIndex);
    }
};

// The required parts:
//   accepts(o): false skips the triangles of materials of that opacity whole;
//   test(local, key): the early depth test, false drops the fragment;
//   write(local, key, fragment): a template over Fragment<M>, true when the strategy kept the
//   fragment (blended, written or stored); the counters count it as stored. The concept tries it
//   with one material's Fragment only: a write() that takes no other fails where it is used.
template <class Sink>
concept FragmentSink = requires(Sink& sink, Opacity o, int local, const DepthKey& key,
                                const Fragment<UnlitMaterial>& fragment) {
    { sink.accepts(o) } -> std::same_as<bool>;
    { sink.test(local, key) } -> std::same_as<bool>;
    { sink.write(local, key, fragment) } -> std::same_as<bool>;
};

// Optional: a run of neighbouring fragments of one row that passed test() and whose surface is
// uniform, in one call, where its loops over the run are cheaper than a write() per fragment;
// returns the number kept. It must give the bits and counts the write() calls would.
template <class Sink>
concept SpanSink = FragmentSink<Sink> && requires(Sink& sink, const UniformSpan& span) {
    { sink.writeSpan(span) } -> std::convertible_to<int>;
};

// What writeRow did with a row: the fragments that passed the depth test, and those kept.
struct RowCounts {
    int passed, stored;
};

// Optional, in place of writeSpan (a sink with both gets writeRow): all the covered fragments of
// a row of a uniform triangle,
// untested. The sink runs the depth tests and the writes of the row together, in SIMD
// (oit/framebuffer_rows.h), with the bits and counts of test() and write() per fragment,
// computing the depths from span.plane.
template <class Sink>
concept RowSink = FragmentSink<Sink> && requires(Sink& sink, const UniformSpan& span) {
    { sink.writeRow(span) } -> std::same_as<RowCounts>;
};

// Optional: true when write() lights a fragment of surface `s`. The rasterizer then lights, a
// vector of fragments at a time (lit_rows.h), the fragments of a lit material that pass test(),
// are not discarded and whose surface shades() accepts, and the Fragment's radiance() returns
// what it computed, the bits evaluateLighting gives.
template <class Sink>
concept LightingSink = FragmentSink<Sink> && requires(const Sink& sink, const Surface& s) {
    { sink.shades(s) } -> std::same_as<bool>;
};

// Optional: the tile's hierarchical depth test, asked of the triangles it accepts, as a GPU's
// Hi-Z culls a triangle against a tile's depth bounds before it rasterizes. True: no fragment of
// t would be kept here, and t is skipped whole, which changes no pixel, only the counts (its
// fragments are not generated, tested or discarded).
template <class Sink>
concept CullingSink = FragmentSink<Sink> && requires(Sink& sink, const SetupTriangle& t) {
    { sink.culls(t) } -> std::same_as<bool>;
};

// The fragment input that is the same at each fragment of t.
inline FragmentInput triangleInput(const SetupTriangle& t, const FrameGeometry& frame) {
    FragmentInput in;
    in.frontFacing = t.frontFacing;
    in.drawIndex = t.drawIndex;
    in.primitiveIndex = t.primitiveIndex;
    in.objectId = t.objectId;
    in.eye = frame.eye;
    return in;
}

// The shaded fragment of a triangle whose material reads no fragment input
// (!readsAttributes): the same at each of its fragments, with the bits the rasterizer gives them.
template <class M>
ShadedFragment uniformShading(const M& material, const SetupTriangle& t,
                              const FrameGeometry& frame) {
    const FragmentInput in = triangleInput(t, frame);
    const Surface s = evaluateSurface(material, in);
    return {evaluateLighting(material, s, in.worldPosition, *frame.lights, frame.eye), s.alpha,
            discards(material, s)};
}

}  // namespace oitref
