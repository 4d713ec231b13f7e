// The fragment stage of one tile: walks the tile's triangles in draw order (submission order
// unless the strategy sorts, raster/draw_order.h), evaluates the fixed-point edge functions at
// each pixel centre, interpolates depth and (perspective-correct) attributes, runs the early
// depth test the sink asks for, calls the material callback, and hands the shaded fragment to the
// sink, through the contract of fragment_sink.h; with the counters it keeps (RasterCounters).
//
// Dispatch happens once per triangle: std::visit picks the material's type, and the fragment
// loop below is instantiated for that type, for the sink type, and for whether the material
// reads interpolated attributes. No fragment pays for a virtual call.
#pragma once

#include "binner.h"
#include "counters.h"
#include "fragment_sink.h"
#include "limits.h"
#include "row_plane.h"
#include "shaded_batch.h"
#include "triangle_setup.h"

#include "shading/material.h"

#include <algorithm>
#include <array>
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
template <FragmentSink Sink>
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
