// The fragment stage of one tile: walks the tile's triangles in draw order (submission order
// unless the strategy sorts, raster/draw_order.h), evaluates the
// fixed-point edge functions at each pixel centre, interpolates depth and (perspective-correct)
// attributes, runs the early depth test the sink asks for, calls the material callback, and
// hands the shaded fragment to the sink.
//
// Dispatch happens once per triangle: std::visit picks the material's type, and the fragment
// loop below is instantiated for that type, for the sink type, and for whether the material
// reads interpolated attributes. No fragment pays for a virtual call.
//
// A Sink provides
//   bool accepts(Opacity o);                     // false skips triangles of such materials
//   bool test(int local, const DepthKey& key);   // early depth: false drops the fragment
//   template <class F> bool write(int local, const DepthKey& key, const F& fragment);
//                                                // true when the strategy kept the fragment
// where `local` indexes the tile's pixels row by row with a stride of limits::kTileSize and
// `fragment` is a Fragment<M> (below). A sink may also provide
//   int writeSpan(const UniformSpan& span);      // the number of fragments kept
// which takes, in one call, a run of neighbouring fragments of one row that passed test() and
// whose surface is uniform (UniformSpan, below): where its loops over the run are cheaper than
// a write() per fragment. It must give the bits and counts the write() calls would. test() may
// depend on nothing that write() changes but pixel `local`'s state: the rasterizer tests a
// run's fragments before it writes any of them, and a triangle's fragments over several rows
// before it writes them (ShadedBatch, below). Or, in place of writeSpan,
//   RowCounts writeRow(const UniformSpan& span); // the fragments that passed, and those kept
// which takes all the covered fragments of a row of such a triangle, untested: the sink runs
// the depth tests and the writes of the row together, in SIMD (oit/framebuffer_rows.h), with
// the bits and counts of test() and write() per fragment, computing the depths from span.plane.
// And a sink may provide
//   bool culls(const SetupTriangle& t);          // true: no fragment of t would be kept here
// the tile's hierarchical depth test, asked of the triangles it accepts, as a GPU's Hi-Z culls a
// triangle against a tile's depth bounds before it rasterizes: a triangle it culls is skipped
// whole, which changes no pixel, only the counts (its fragments are not generated, tested or
// discarded). And a sink may provide
//   bool shades(const Surface& s);               // true: write() lights a fragment of s
// which lets the rasterizer light, a vector of fragments at a time (lit_rows.h), the fragments
// of a lit material that write() would light one by one: it lights those that pass test(),
// are not discarded and whose surface shades() accepts, and the Fragment's radiance() returns
// what it computed, the bits evaluateLighting gives.
#pragma once

#include "binner.h"
#include "counters.h"
#include "depth_order.h"
#include "limits.h"
#include "lit_rows.h"
#include "row_plane.h"
#include "triangle_setup.h"

#include "shading/material.h"

#include <algorithm>
#include <array>
#include <concepts>
#include <cstdint>
#include <span>
#include <type_traits>

namespace oitref {

struct RasterCounters {
    std::uint64_t generated = 0;    // covered pixel centres
    std::uint64_t depthTested = 0;  // early depth tests run
    std::uint64_t depthPassed = 0;  // fragments that passed and were shaded
    std::uint64_t discarded = 0;    // fragments the material discarded
    std::uint64_t stored = 0;       // fragments the strategy kept (blended, written or stored)

    // The stats JSON's "fragments" object.
    static constexpr auto fields() {
        using F = CounterField<RasterCounters>;
        return std::array{F{"generated", &RasterCounters::generated},
                          F{"depth_tested", &RasterCounters::depthTested},
                          F{"passed", &RasterCounters::depthPassed},
                          F{"discarded", &RasterCounters::discarded},
                          F{"stored", &RasterCounters::stored}};
    }
    RasterCounters& operator+=(const RasterCounters& o) {
        addCounters(*this, o);
        return *this;
    }
};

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

template <class Sink>
concept SpanSink = requires(Sink& sink, const UniformSpan& span) {
    { sink.writeSpan(span) } -> std::convertible_to<int>;
};

struct RowCounts {
    int passed, stored;
};

template <class Sink>
concept RowSink = requires(Sink& sink, const UniformSpan& span) {
    { sink.writeRow(span) } -> std::same_as<RowCounts>;
};

template <class Sink>
concept LightingSink = requires(const Sink& sink, const Surface& s) {
    { sink.shades(s) } -> std::same_as<bool>;
};

template <class Sink>
concept CullingSink = requires(Sink& sink, const SetupTriangle& t) {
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

namespace detail {

// The pixels [lo, hi] of a row of n pixels where an edge function that starts at `value` and
// grows by `step` per pixel is >= 0: an interval, since the function is linear. Exact integer
// arithmetic, so that the row covers the pixels the per-pixel sign test would.
inline void clipToEdge(std::int64_t value, std::int64_t step, int n, int& lo, int& hi) {
    if (step == 0) {
        if (value < 0) hi = -1;
    } else if (step > 0) {
        if (value < 0)
            lo = int(
                std::min<std::int64_t>(n, std::max<std::int64_t>(lo, (-value + step - 1) / step)));
    } else if (value < 0) {
        hi = -1;
    } else {
        hi = int(std::min<std::int64_t>(hi, value / -step));
    }
    if (hi >= n) hi = n - 1;
}

// Window depth and screen-space barycentrics (l1, l2) of the pixels [lo, hi] of a row
// (RowPlane), in a loop the compiler vectorizes: the bits of computing pixel by pixel.
inline void rowDepths(const RowPlane& plane, int lo, int hi, float* l1, float* l2, float* depth) {
    for (int k = lo; k <= hi; ++k) {
        const float a = plane.l1(k), b = plane.l2(k);
        l1[k] = a;
        l2[k] = b;
        depth[k] = plane.depth(a, b);
    }
}

// Hands the fragments lo ... hi of `span`'s row to the sink run by run: the depth tests of the
// row first, in a loop the compiler vectorizes where the sink's test allows (no branches, the
// sink's depths stored as DepthKeyArray), then each run of neighbouring fragments that passed
// in one writeSpan call.
template <SpanSink Sink>
void writeRuns(Sink& sink, UniformSpan& span, int lo, int hi, std::uint64_t& passed,
               std::uint64_t& stored) {
    bool pass[limits::kTileSize];
    for (int k = lo; k <= hi; ++k) pass[k] = sink.test(span.local + k, span.key(k));
    for (int k = lo; k <= hi; ++k) {
        if (!pass[k]) continue;
        int end = k + 1;
        while (end <= hi && pass[end]) ++end;
        span.lo = k;
        span.hi = end - 1;
        passed += std::uint64_t(end - k);
        stored += std::uint64_t(sink.writeSpan(span));
        k = end;  // failed its test, or lies past the row
    }
}

// What a triangle whose material reads no fragment input has in place of a ShadedBatch.
struct NoBatch {
    template <class... A> explicit NoBatch(const A&...) {}
};

// The fragments of a triangle whose material reads fragment inputs, a batch of up to a tile's
// row at a time, gathered over its rows so that a thin triangle's short rows fill vectors too:
// the depth tests as the rows come (add), then for the fragments that passed (flush) their
// attributes (AttributeRow) and surfaces, then, where the sink lights fragments as it writes them
// and the model is lit, their light evaluation (lightRow), each a vector of fragments at a time;
// then the writes, in the order the fragments came. A fragment's write may follow the tests of
// later rows: test() and write() touch only their own pixel.
template <class M, class Sink> class ShadedBatch {
public:
    ShadedBatch(std::uint32_t index, const M& material, const FrameGeometry& frame, Sink& sink,
                FragmentInput& in, const DepthKey& key)
        : index_(index), material_(material), frame_(frame), sink_(sink), in_(in), key_(key) {}

    // Tests the fragments lo ... hi of a row at tile pixels rowLocal + k (window x0 + k, y).
    void add(int rowLocal, int x0, int y, int lo, int hi, const float* l1, const float* l2,
             const float* depth) {
        if (n_ + (hi - lo + 1) > limits::kTileSize) flush();
        for (int k = lo; k <= hi; ++k) {
            key_.depth = depth[k];
            if (!sink_.test(rowLocal + k, key_)) continue;
            local_[n_] = rowLocal + k;
            x_[n_] = x0 + k;
            y_[n_] = y;
            depth_[n_] = depth[k];
            l1_[n_] = l1[k];
            l2_[n_] = l2[k];
            ++n_;
        }
    }

    void flush();

    std::uint64_t passed = 0, discarded = 0, stored = 0;

private:
    void fill(int j) {
        in_.pixel = {x_[j], y_[j]};
        in_.windowDepth = depth_[j];
        attributes_.input(j, in_);
    }

    std::uint32_t index_;
    const M& material_;
    const FrameGeometry& frame_;
    Sink& sink_;
    FragmentInput& in_;
    DepthKey key_;
    int n_ = 0;
    int local_[limits::kTileSize], x_[limits::kTileSize], y_[limits::kTileSize];
    float depth_[limits::kTileSize], l1_[limits::kTileSize], l2_[limits::kTileSize];
    AttributeRow attributes_;
};

template <class M, class Sink> void ShadedBatch<M, Sink>::flush() {
    const int n = n_;
    if (n == 0) return;
    n_ = 0;
    passed += std::uint64_t(n);
    attributes_.interpolate(frame_.triangles[index_], l1_, l2_, n);
    int discardedHere = 0, storedHere = 0;
    const auto write = [&](int j, const Surface& surface, const glm::vec3* radiance) {
        key_.depth = depth_[j];
        if (sink_.write(local_[j], key_,
                        Fragment<M>{in_, surface, material_, frame_, index_, false, l1_[j], l2_[j],
                                    radiance}))
            ++storedHere;
    };
    constexpr bool kLitRows = LightingSink<Sink> && !std::is_same_v<M, UnlitMaterial>;
    if constexpr (!kLitRows) {
        // Nothing to light in between: each surface goes from the callback to the sink.
        for (int j = 0; j < n; ++j) {
            fill(j);
            const Surface surface = evaluateSurface(material_, in_);
            if (discards(material_, surface))
                ++discardedHere;
            else
                write(j, surface, nullptr);
        }
    } else {
        Surface surface[limits::kTileSize];
        LitRow lit;
        RadianceRow radiance;
        int litIndex[limits::kTileSize];
        for (int j = 0; j < n; ++j) {
            fill(j);
            // Field by field: a whole-struct copy of the material's result loaded it in 16-byte
            // pieces while its fields were still in the store buffer, a failed store-to-load
            // forward each (bench/RESULTS.md "Lit fragments in rows").
            const Surface f = evaluateSurface(material_, in_);
            Surface& to = surface[j];
            to.baseColor = f.baseColor;
            to.alpha = f.alpha;
            to.emissive = f.emissive;
            to.normal = f.normal;
            to.roughness = f.roughness;
            to.metallic = f.metallic;
            litIndex[j] = -1;
            if (discards(material_, to) || !sink_.shades(to)) continue;
            litIndex[j] = lit.n;
            lit.push(to, in_.worldPosition);
        }
        if (lit.n > 0) lightRow(material_, lit, *frame_.lights, frame_.eye, radiance);
        for (int j = 0; j < n; ++j) {
            if (discards(material_, surface[j])) {
                ++discardedHere;
                continue;
            }
            fill(j);
            if (litIndex[j] < 0) {
                write(j, surface[j], nullptr);
            } else {
                const glm::vec3 c = radiance.at(litIndex[j]);
                write(j, surface[j], &c);
            }
        }
    }
    discarded += std::uint64_t(discardedHere);
    stored += std::uint64_t(storedHere);
}

template <bool kAttributes, class M, class Sink>
void rasterizeTriangle(std::uint32_t index, const M& material, const FrameGeometry& frame,
                       const TileRect& rect, Sink& sink, RasterCounters& totals) {
    const SetupTriangle& t = frame.triangles[index];
    const int x0 = std::max(rect.x0, t.minX), x1 = std::min(rect.x1 - 1, t.maxX);
    const int y0 = std::max(rect.y0, t.minY), y1 = std::min(rect.y1 - 1, t.maxY);
    if (x0 > x1 || y0 > y1) return;

    const std::int64_t s = limits::kSubPixelScale;
    const std::int64_t px0 = x0 * s + limits::kHalfPixel, py0 = y0 * s + limits::kHalfPixel;
    // row: the biased edge values (E + bias >= 0 inside) at the row's first pixel.
    std::int64_t row[3], stepX[3], stepY[3];
    for (int k = 0; k < 3; ++k) {
        row[k] = t.edge[k].at(px0, py0) + t.bias[k];
        stepX[k] = t.edge[k].a * s;
        stepY[k] = t.edge[k].b * s;
    }
    const int n = x1 - x0 + 1;
    const float invArea = 1.0f / static_cast<float>(t.area2);
    const float z0 = t.windowDepth[0];
    const float dz1 = t.windowDepth[1] - z0, dz2 = t.windowDepth[2] - z0;

    FragmentInput in = triangleInput(t, frame);
    DepthKey key{0.0f, t.drawIndex, t.primitiveIndex};
    // A material that reads no fragment input (readsAttributes) has one surface for the whole
    // triangle: evaluated once here, as a shader compiler hoists what does not vary.
    Surface uniform;
    if constexpr (!kAttributes) uniform = evaluateSurface(material, in);
    float l1[limits::kTileSize], l2[limits::kTileSize], depth[limits::kTileSize];
    // The run and row interfaces (SpanSink, RowSink) for such triangles: their fragments all
    // shade alike.
    constexpr bool kRows = !kAttributes && RowSink<Sink>;
    constexpr bool kSpans = !kAttributes && (SpanSink<Sink> || kRows);
    ShadedFragment uniformShaded;
    if constexpr (kSpans) uniformShaded = uniformShading(material, t, frame);
    const bool spans = kSpans && !uniformShaded.discarded;
    UniformSpan span{t, index, uniform, uniformShaded, t.drawIndex, t.primitiveIndex,
                     0, 0,     -1,      depth,         l1,          l2,
                     {}};
    RowPlane& plane = span.plane;
    plane.s1 = double(stepX[1]);
    plane.s2 = double(stepX[2]);
    plane.invArea = invArea;
    plane.z0 = z0;
    plane.dz1 = dz1;
    plane.dz2 = dz2;
    // Counted locally: increments through the caller's reference would go to memory per pixel.
    std::uint64_t generated = 0, passed = 0, discarded = 0, stored = 0;
    // The fragments of a triangle that reads fragment inputs go through a ShadedBatch.
    using Batch = std::conditional_t<kAttributes, ShadedBatch<M, Sink>, NoBatch>;
    Batch batch(index, material, frame, sink, in, key);

    for (int y = y0; y <= y1; ++y, row[0] += stepY[0], row[1] += stepY[1], row[2] += stepY[2]) {
        // The covered pixels of a row of a triangle are one interval: find it, then compute
        // its depths in one vectorized loop and hand its fragments to the sink, run by run or
        // one by one.
        int lo = 0, hi = n - 1;
        for (int k = 0; k < 3; ++k) clipToEdge(row[k], stepX[k], n, lo, hi);
        plane.e1 = double(row[1] - t.bias[1]);
        plane.e2 = double(row[2] - t.bias[2]);
        if (lo <= hi) {
            if (!(kRows && spans)) rowDepths(plane, lo, hi, l1, l2, depth);
            generated += std::uint64_t(hi - lo + 1);
        }
        const int rowLocal = (y - rect.y0) * limits::kTileSize + (x0 - rect.x0);
        if constexpr (kAttributes) {
            if (lo <= hi) batch.add(rowLocal, x0, y, lo, hi, l1, l2, depth);
            continue;
        }
        if constexpr (kSpans) {
            if (spans) {
                span.local = rowLocal;
                if constexpr (kRows) {
                    if (lo <= hi) {
                        span.lo = lo;
                        span.hi = hi;
                        const RowCounts c = sink.writeRow(span);
                        passed += std::uint64_t(c.passed);
                        stored += std::uint64_t(c.stored);
                    }
                } else {
                    writeRuns(sink, span, lo, hi, passed, stored);
                }
                continue;
            }
        }
        for (int k = lo; k <= hi; ++k) {
            const int local = rowLocal + k;
            key.depth = depth[k];
            if (!sink.test(local, key)) continue;
            ++passed;
            in.pixel = {x0 + k, y};
            in.windowDepth = key.depth;
            if (discards(material, uniform))
                ++discarded;
            else if (sink.write(
                         local, key,
                         Fragment<M>{in, uniform, material, frame, index, true, l1[k], l2[k]}))
                ++stored;
        }
    }
    if constexpr (kAttributes) {
        batch.flush();
        passed = batch.passed;
        discarded = batch.discarded;
        stored = batch.stored;
    }
    totals.generated += generated;
    totals.depthTested += generated;  // every covered sample takes the early test
    totals.depthPassed += passed;
    totals.discarded += discarded;
    totals.stored += stored;
}

}  // namespace detail

// Rasterizes the triangles `indices` of `frame` inside `rect` into `sink`.
template <class Sink>
void rasterizeTile(const FrameGeometry& frame, std::span<const std::uint32_t> indices,
                   const TileRect& rect, Sink& sink, RasterCounters& counters) {
    for (const std::uint32_t i : indices) {
        std::visit(
            [&](const auto& material) {
                if (!sink.accepts(opacityOf(material))) return;
                if constexpr (CullingSink<Sink>)
                    if (sink.culls(frame.triangles[i])) return;
                if (readsAttributes(material))
                    detail::rasterizeTriangle<true>(i, material, frame, rect, sink, counters);
                else
                    detail::rasterizeTriangle<false>(i, material, frame, rect, sink, counters);
            },
            frame.materials[frame.triangles[i].materialIndex]);
    }
}

}  // namespace oitref
