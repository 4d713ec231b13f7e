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
// `fragment` is a Fragment<M> (below).
#pragma once

#include "binner.h"
#include "depth_order.h"
#include "limits.h"
#include "triangle_setup.h"

#include "shading/material.h"

#include <cstdint>
#include <span>

namespace oitref {

struct RasterCounters {
    std::uint64_t generated = 0;    // covered pixel centres
    std::uint64_t depthTested = 0;  // early depth tests run
    std::uint64_t depthPassed = 0;  // fragments that passed and were shaded
    std::uint64_t discarded = 0;    // fragments the material discarded
    std::uint64_t stored = 0;       // fragments the strategy kept (blended, written or stored)

    RasterCounters& operator+=(const RasterCounters& o) {
        generated += o.generated;
        depthTested += o.depthTested;
        depthPassed += o.depthPassed;
        discarded += o.discarded;
        stored += o.stored;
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

    bool opaque() const { return surface.alpha >= 1.0f; }
    // The view depth also where the material reads no attributes (input.viewDepth is then not
    // set): interpolated on demand, with the bits interpolateAttributes gives it.
    float viewDepth() const {
        return uniformSurface ? interpolateViewDepth(frame.triangles[triangle], l1, l2)
                              : input.viewDepth;
    }
    glm::vec3 radiance() const {
        return evaluateLighting(material, surface, input.worldPosition, *frame.lights, frame.eye);
    }
    ShadedFragment shaded() const { return {radiance(), surface.alpha, false}; }
};

namespace detail {

template <bool kAttributes, class M, class Sink>
void rasterizeTriangle(std::uint32_t index, const M& material, const FrameGeometry& frame,
                       const TileRect& rect, Sink& sink, RasterCounters& totals) {
    const SetupTriangle& t = frame.triangles[index];
    const int x0 = std::max(rect.x0, t.minX), x1 = std::min(rect.x1 - 1, t.maxX);
    const int y0 = std::max(rect.y0, t.minY), y1 = std::min(rect.y1 - 1, t.maxY);
    if (x0 > x1 || y0 > y1) return;

    const std::int64_t s = limits::kSubPixelScale;
    const std::int64_t px0 = x0 * s + limits::kHalfPixel, py0 = y0 * s + limits::kHalfPixel;
    std::int64_t row[3], stepX[3], stepY[3], bias[3];
    for (int k = 0; k < 3; ++k) {
        row[k] = t.edge[k].at(px0, py0) + t.bias[k];
        stepX[k] = t.edge[k].a * s;
        stepY[k] = t.edge[k].b * s;
        bias[k] = t.bias[k];
    }
    const float invArea = 1.0f / static_cast<float>(t.area2);
    const float z0 = t.windowDepth[0];
    const float dz1 = t.windowDepth[1] - z0, dz2 = t.windowDepth[2] - z0;

    FragmentInput in;
    in.frontFacing = t.frontFacing;
    in.drawIndex = t.drawIndex;
    in.primitiveIndex = t.primitiveIndex;
    in.objectId = t.objectId;
    in.eye = frame.eye;
    DepthKey key{0.0f, t.drawIndex, t.primitiveIndex};
    // A material that reads no fragment input (readsAttributes) has one surface for the whole
    // triangle: evaluated once here, as a shader compiler hoists what does not vary.
    Surface uniform;
    if constexpr (!kAttributes) uniform = evaluateSurface(material, in);
    // Counted locally: increments through the caller's reference would go to memory per pixel.
    std::uint64_t generated = 0, passed = 0, discarded = 0, stored = 0;

    for (int y = y0; y <= y1; ++y) {
        std::int64_t c0 = row[0], c1 = row[1], c2 = row[2];
        int local = (y - rect.y0) * limits::kTileSize + (x0 - rect.x0);
        for (int x = x0; x <= x1; ++x, ++local, c0 += stepX[0], c1 += stepX[1], c2 += stepX[2]) {
            if ((c0 | c1 | c2) < 0) continue;  // some edge function is negative: outside
            ++generated;
            const float l1 = static_cast<float>(c1 - bias[1]) * invArea;
            const float l2 = static_cast<float>(c2 - bias[2]) * invArea;
            key.depth = z0 + l1 * dz1 + l2 * dz2;
            if (!sink.test(local, key)) continue;
            ++passed;
            in.pixel = {x, y};
            in.windowDepth = key.depth;
            const auto emit = [&](const Surface& surface) {
                if (discards(material, surface))
                    ++discarded;
                else
                    stored += sink.write(local, key,
                                         Fragment<M>{in, surface, material, frame, index,
                                                     !kAttributes, l1, l2})
                                  ? 1
                                  : 0;
            };
            if constexpr (kAttributes) {
                interpolateAttributes(t, l1, l2, in);
                emit(evaluateSurface(material, in));
            } else {
                emit(uniform);
            }
        }
        row[0] += stepY[0];
        row[1] += stepY[1];
        row[2] += stepY[2];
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
                if (readsAttributes(material))
                    detail::rasterizeTriangle<true>(i, material, frame, rect, sink, counters);
                else
                    detail::rasterizeTriangle<false>(i, material, frame, rect, sink, counters);
            },
            frame.materials[frame.triangles[i].materialIndex]);
    }
}

}  // namespace oitref
