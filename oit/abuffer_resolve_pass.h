// The A-buffer's shade-compositing pass over a block or a tile (seed 000 §3-4, the deferred
// pipeline's second stage): for each pixel, its list's fragments in front of the G-buffer's
// opaque surface visited nearest first in the variant's order (abuffer_list_order.h), shaded and
// composited front to back (under), then the opaque surface lit and the background behind; the
// pixel's colour, depth and count written out. Internal to the A-buffer strategy.
#pragma once

#include "abuffer_common.h"
#include "abuffer_list_order.h"
#include "abuffer_resolve.h"
#include "abuffer_storage.h"
#include "abuffer_strategy.h"
#include "compositing.h"
#include "strategy.h"

#include "raster/image.h"
#include "raster/limits.h"
#include "shading/light_grid.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace oitref::abuffer {

// kGrid: lights from each pixel's light-grid cell (and depth slice), else all of the frame's (a
// template parameter, so that a frame without a grid carries no cell and tests no pointer per
// fragment).
namespace {  // internal linkage: see run()
template <ABufferVariant V, bool kGrid> class ResolvePass {
public:
    struct Settings {
        glm::vec4 background;  // premultiplied, behind everything
        float saturation;      // where the * variants stop compositing
        int postsortArray;     // ppll-postsort's array
        DeepFrame* deep;       // render --deep: where each pixel's surfaces go, or null
        // Lit fragments shaded a vector at a time (shadeCollected) rather than one by one as
        // the lists are visited: the same bits (setLitResolveInVectors).
        bool batched;
    };

    ResolvePass(const FrameGeometry& frame, const ABufferView& view, ResolveScratch& scratch,
                const Settings& settings)
        : frame_(frame), view_(view), scratch_(scratch), settings_(settings) {}

    // Resolves the pixels of `r` (within work's tile) into `out`, counting into `c`. The
    // per-fragment steps are lambdas over this function's locals, and the pass has internal
    // linkage (the header has one includer, abuffer_strategy.cpp): written as member functions
    // of a class with external linkage, the same steps made presort-lf's stage 2 on planes-64
    // (1 thread) 1.2x as long as the function this was carved from; so, within noise.
    [[gnu::always_inline]] void run(const TileWork& work, const TileRect& r, Image& out,
                                    TileCounters& c) {
        const FrameGeometry& frame = frame_;
        const ABufferView view = view_;
        const bool early = V.earlyTermination;
        const float saturation = settings_.saturation;
        DeepFrame* const deep = settings_.deep;
        RecordShader shader(frame, view);
        std::array<Pixel, kResolveLanes> pixels;
        // The lights of a fragment at `key` in pixel p: its cell's (and depth slice's) or all.
        const auto lightsOf = [&frame](const Pixel& p, FragmentKey key) -> decltype(auto) {
            if constexpr (kGrid)
                return p.cell.inSlice(frame.lightGrid->sliceOf(keyDepth(key)));
            else
                return *frame.lights;
        };
        // render --deep: each composited surface of the pixel, recorded as it is blended.
        const auto capture = [&](std::size_t pixel, FragmentKey key, const glm::vec4& color) {
            const SetupTriangle& t = frame.triangles[std::uint32_t(key)];
            deep->pixels[pixel].push_back(
                {color, keyDepth(key), t.drawIndex, t.primitiveIndex, t.objectId});
        };
        // Blends one fragment into its pixel; false once compositing should stop.
        const auto blend = [&](Pixel& p, FragmentKey key, std::uint32_t record) {
            if (key >= p.opaque) return false;
            const glm::vec4 shaded = shader.premultiplied(record, lightsOf(p, key));
            p.acc = compositing::under(p.acc, shaded);
            if (deep) capture(p.pixel, key, shaded);
            ++p.composited;
            return !(early && p.acc.a >= saturation);
        };
        // A frame with lit materials composites in two steps, so that their fragments are lit a
        // vector at a time (shadeCollected): collect visits the lists, accumulating only the
        // alpha, which is all that decides where compositing stops (under()'s alpha channel, the
        // same operations), and keeps the fragments; then shadeAndComposite shades them, and
        // composites them in the order they came. The same bits as blend.
        const auto collect = [&](Pixel& p, FragmentKey key, std::uint32_t record) {
            if (key >= p.opaque) return false;
            const float a =
                ShadedFragment{glm::vec3(0.0f), view.record(record).alpha, false}.premultiplied().a;
            p.acc.a = p.acc.a + (1.0f - p.acc.a) * a;
            scratch_.composited[std::size_t(&p - pixels.data())].push_back({key, record, {}});
            ++p.composited;
            return !(early && p.acc.a >= saturation);
        };
        const auto shadeAndComposite = [&](int n) {
            shadeCollected(frame, view, shader, scratch_.composited, n,
                           [&](int i, FragmentKey key) -> decltype(auto) {
                               return lightsOf(pixels[std::size_t(i)], key);
                           });
            for (int i = 0; i < n; ++i) {
                Pixel& p = pixels[std::size_t(i)];
                std::vector<Composited>& fragments = scratch_.composited[std::size_t(i)];
                p.acc = compositing::Rgba(0.0f);
                for (const Composited& f : fragments) {
                    p.acc = compositing::under(p.acc, f.color);
                    if (deep) capture(p.pixel, f.key, f.color);
                }
                fragments.clear();
            }
        };
        const bool lists = mayBeTransparent(frame);
        for (int y = r.y0; y < r.y1; ++y)
            for (int x0 = r.x0; x0 < r.x1; x0 += kResolveLanes) {
                const int n = std::min(kResolveLanes, r.x1 - x0);
                beginPixels(pixels, work, x0, y, n, out, lists, c);
                if (lists) {
                    if (settings_.batched) {
                        visitInOrder<V>(view, pixels, n, settings_.postsortArray, scratch_.order, c,
                                        collect);
                        shadeAndComposite(n);
                    } else {
                        visitInOrder<V>(view, pixels, n, settings_.postsortArray, scratch_.order, c,
                                        blend);
                    }
                }
                // Behind the transparent fragments: the opaque surface, lit, then the
                // background; the pixels written out.
                for (int i = 0; i < n; ++i) {
                    Pixel& p = pixels[std::size_t(i)];
                    if (p.opaque != kFarthestKey) {
                        const glm::vec3 lit =
                            radiance(frame, view.opaqueSurface(p.slot), lightsOf(p, p.opaque));
                        p.acc = compositing::under(p.acc, glm::vec4(lit, 1.0f));
                        if (deep) capture(p.pixel, p.opaque, glm::vec4(lit, 1.0f));
                    }
                    p.acc = compositing::under(p.acc, settings_.background);
                    const std::size_t o = out.index(x0 + i, y);
                    out.color[o] = p.acc;
                    out.depth[o] = p.opaque != kFarthestKey ? keyDepth(p.opaque) : 1.0f;
                    out.transparentCount[o] = std::uint32_t(p.composited);
                    c.composited += p.composited;
                }
            }
    }

private:
    struct NoCell {};
    // A pixel of the pass: what its fragments have accumulated so far.
    struct Pixel {
        std::size_t slot = 0;
        std::size_t pixel = 0;  // in the image
        FragmentKey opaque = kFarthestKey;
        compositing::Rgba acc{0.0f};
        std::uint64_t composited = 0;
        [[no_unique_address]] std::conditional_t<kGrid, LightCell, NoCell> cell{};
    };

    // The n pixels from (x0, y) on: their slots, cells and opaque surfaces.
    void beginPixels(std::array<Pixel, kResolveLanes>& pixels, const TileWork& work, int x0, int y,
                     int n, const Image& out, bool lists, TileCounters& c) {
        for (int i = 0; i < n; ++i) {
            Pixel& p = pixels[std::size_t(i)];
            const int local = (y - work.rect.y0) * limits::kTileSize + (x0 + i - work.rect.x0);
            p = {ABufferStorage::slot(work.tileIndex, local),
                 out.index(x0 + i, y),
                 kFarthestKey,
                 {},
                 0,
                 {}};
            if (settings_.deep)
                settings_.deep->pixels[p.pixel].clear();  // a pass again: its last one counts
            if constexpr (kGrid) p.cell = frame_.lightGrid->cellOfPixel(x0 + i, y);
            p.opaque = view_.opaqueKey(p.slot);
            if (lists) c.maxList = std::max<std::uint64_t>(c.maxList, view_.listLength(p.slot));
        }
    }

    const FrameGeometry& frame_;
    const ABufferView& view_;
    ResolveScratch& scratch_;
    const Settings settings_;
};
}  // namespace

}  // namespace oitref::abuffer
