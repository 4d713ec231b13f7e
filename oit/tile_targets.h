// The tile's framebuffer that most strategies (every one but the A-buffer family, the peeling
// passes' own targets aside) render into, as a GPU renders into its colour and depth targets: one
// tile's colour, opaque depth and transparent-fragment count (TileTargets), the opaque pass with
// depth test and write that each of them runs first, the transparent pass of those that take each
// transparent fragment in front of the opaque surface (TransparentFragmentSink), and their frame
// settings and memory accounting (TileTargetsStrategy). The blending strategies built on them are
// framebuffer_blend.h.
#pragma once

#include "framebuffer_rows.h"
#include "strategy.h"

#include "raster/color_array.h"
#include "raster/depth_order.h"
#include "raster/fragment_sink.h"
#include "raster/limits.h"

#include <array>

namespace oitref {

// One tile's colour, opaque depth and transparent-fragment count.
struct TileTargets {
    static constexpr int kPixels = limits::kTileSize * limits::kTileSize;
    DepthKeyArray<kPixels> opaque;
    ColorArray<kPixels> color;
    // Padded like the colour, for the row kernels' whole-vector loads.
    std::array<std::uint32_t, kPixels + limits::kSimdPad> transparentCount;
    static constexpr std::size_t kPaddingBytes = DepthKeyArray<kPixels>::kPaddingBytes +
                                                 ColorArray<kPixels>::kPaddingBytes +
                                                 limits::kSimdPad * sizeof(std::uint32_t);

    // The worker's instance (TileWork::scratch), cleared to `background`.
    static TileTargets& cleared(TileWork& work, const glm::vec4& background) {
        TileTargets& targets = work.scratch<TileTargets>();
        targets.clear(background);
        return targets;
    }

    void clear(const glm::vec4& background) {
        opaque.fill(DepthKey::farthest());
        color.fill(background);
        transparentCount.fill(0);
    }
    // A transparent fragment composited at pixel i: the one place where a scalar sink updates
    // the AOVs that follow composited fragments (the count), so that it names none of them. The
    // vector paths update them in framebuffer_rows.cpp (the RowOp kernels and WBOIT's rows).
    void composited(int i) { ++transparentCount[std::size_t(i)]; }
    // Copies the tile into the output image.
    void store(const TileRect& rect, Image& out) const;
    // The targets from pixel i on, for a row kernel.
    RowTargets row(int i) {
        return {color.channel(0) + i,     color.channel(1) + i,         color.channel(2) + i,
                color.channel(3) + i,     transparentCount.data() + i,  opaque.depths() + i,
                opaque.drawIndices() + i, opaque.primitiveIndices() + i};
    }
};

// The row kernel's view of a row of a uniform triangle: its fragments lo ... hi with colour
// `source`.
inline RowFragments rowFragments(const UniformSpan& span, const glm::vec4& source, bool writeKeys) {
    return {span.plane,          span.lo, span.size(), span.drawIndex,
            span.primitiveIndex, source,  writeKeys};
}

// Depth test and write for opaque fragments. With kAllOpaque every fragment counts as opaque
// (the `opaque` strategy: alpha ignored); otherwise transparent fragments are left for later.
template <bool kAllOpaque> struct OpaquePassSink {
    TileTargets& targets;

    bool accepts(Opacity o) const { return kAllOpaque || o != Opacity::NeverOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedesWithoutBranches(key, targets.opaque[i]);
    }
    bool shades(const Surface& s) const { return kAllOpaque || s.alpha >= 1.0f; }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (!kAllOpaque && !f.opaque()) return false;
        targets.opaque[i] = key;
        targets.color.set(i, glm::vec4(f.radiance(), 1.0f));
        return true;
    }
    RowCounts writeRow(const UniformSpan& span) {
        const bool keep = kAllOpaque || span.shaded.opaque();
        const int passed =
            blendRow(keep ? RowOp::Opaque : RowOp::Count, targets.row(span.local + span.lo),
                     rowFragments(span, glm::vec4(span.shaded.color, 1.0f), true));
        return {passed, keep ? passed : 0};
    }
};

// The transparent pass of a strategy that takes each transparent fragment in front of the
// opaque surface as a pixel, its depth key and its premultiplied colour: Derived::add(i, key,
// colour) does the strategy's work (a k-buffer insertion, an accumulation ...). A run of a
// uniform triangle calls add at each of its pixels.
template <class Derived> struct TransparentFragmentSink {
    TileTargets& targets;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedesWithoutBranches(key, targets.opaque[i]);
    }
    bool shades(const Surface& s) const { return !(s.alpha >= 1.0f); }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        static_cast<Derived&>(*this).add(i, key, f.shaded().premultiplied());
        return true;
    }
    int writeSpan(const UniformSpan& span) {
        if (span.shaded.opaque()) return 0;
        const glm::vec4 c = span.shaded.premultiplied();
        for (int x = span.lo; x <= span.hi; ++x)
            static_cast<Derived&>(*this).add(span.local + x, span.key(x), c);
        return span.size();
    }
};

// The frame settings and memory accounting of the strategies that render into TileTargets.
class TileTargetsStrategy : public Strategy {
public:
    void beginFrame(const FrameSettings& settings) override { settings_ = settings; }
    // Every buffer of these strategies is one value or array per pixel of a tile in flight,
    // in the worker's tile scratch: the measured scratch, less the row kernels' padding, over
    // the tile's pixels.
    double bytesPerPixel(std::size_t tileScratch) const override {
        return double(tileScratch - scratchPadding()) / double(TileTargets::kPixels);
    }

protected:
    // The padding bytes of the strategy's scratch (kPaddingBytes of its padded arrays).
    virtual std::size_t scratchPadding() const { return TileTargets::kPaddingBytes; }
    FrameSettings settings_;
};

}  // namespace oitref
