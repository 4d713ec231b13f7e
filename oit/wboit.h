// `wboit` and `wboit-prepass`: weighted blended order-independent transparency (McGuire &
// Bavoil 2013; seed 001 §2.3.4, §3.3, Fig. 3.4). An opaque pass with depth test and write; the
// optional depth pre-pass that finds each pixel's nearest transparent surface; one transparent
// pass that accumulates weighted colour and revealage with commutative blending; a full-screen
// resolve (compositing::weightedResolve). One geometry pass for the transparent surfaces (two
// with the pre-pass), constant memory per pixel, approximate.
#pragma once

#include "tile_targets.h"
#include "wboit_weights.h"

#include "shading/formats.h"

namespace oitref {

// A tile's weighted-blending buffers beside its TileTargets.
struct WeightedTargets {
    static constexpr int kPixels = TileTargets::kPixels;
    ColorArray<kPixels> accum;  // sum of weight * premultiplied colour
    // Padded, like the colour, for the row kernel (wboitRow).
    std::array<float, kPixels + limits::kSimdPad> revealage;  // product of (1 - alpha)
    // The pre-pass's nearest transparent surface: window depth (the z-buffer it tests) and
    // view depth (what weights a, b, c, eq7-9 read).
    std::array<float, kPixels + limits::kSimdPad> nearestWindow, nearestView;
    static constexpr std::size_t kPaddingBytes =
        ColorArray<kPixels>::kPaddingBytes + 3 * limits::kSimdPad * sizeof(float);

    // The accumulation's state from pixel i on, with the opaque keys of `targets`.
    WboitRowTargets row(TileTargets& targets, int i) {
        return {targets.opaque.depths() + i,
                targets.opaque.drawIndices() + i,
                targets.opaque.primitiveIndices() + i,
                accum.channel(0) + i,
                accum.channel(1) + i,
                accum.channel(2) + i,
                accum.channel(3) + i,
                revealage.data() + i,
                targets.transparentCount.data() + i,
                nearestWindow.data() + i,
                nearestView.data() + i};
    }
};

// --wboit-weight, of wboit and wboit-prepass.
inline constexpr OptionSpec kWboitWeightOption{
    "wboit-weight",
    "Weight function of wboit and wboit-prepass: a, b, c, d (seed 001 Fig. 3.3) or eq7 ... eq10 "
    "(McGuire & Bavoil 2013)",
    OptionSpec::Kind::Choice,
    "a",
    0,
    0,
    wboit::kWeightNames};
// --wboit-accum-format and --wboit-reveal-format: the targets' storage (shading/formats.h). Each
// blend reads the stored value, blends in float32 and stores the result converted, as blending
// hardware does. float32 by default; McGuire & Bavoil 2013 draw into RGBA16F and R8. A format of
// less than float32 takes the per-fragment path (the row kernels keep float32 sums).
inline constexpr std::string_view kWboitAccumFormats[] = {"rgba32f", "rgba16f", "rgba8",
                                                          "rgba8-srgb", "rgb10a2"};
inline constexpr std::string_view kWboitRevealFormats[] = {"r32f", "r16f", "r8"};
inline constexpr OptionSpec kWboitAccumFormatOption{
    "wboit-accum-format",
    "Storage of the weighted colour sums of wboit and wboit-prepass: rgba32f, rgba16f (McGuire & "
    "Bavoil 2013; sums past 65504 overflow to infinity), or rgba8, rgba8-srgb, rgb10a2 (clamp at "
    "1, "
    "which weights up to 3000 reach at once)",
    OptionSpec::Kind::Choice,
    "rgba32f",
    0,
    0,
    kWboitAccumFormats};
inline constexpr OptionSpec kWboitRevealFormatOption{
    "wboit-reveal-format",
    "Storage of the revealage of wboit and wboit-prepass: r32f, r16f or r8 (McGuire & Bavoil 2013)",
    OptionSpec::Kind::Choice,
    "r32f",
    0,
    0,
    kWboitRevealFormats};
inline constexpr const OptionSpec* kWboitOptions[] = {&kWboitWeightOption, &kWboitAccumFormatOption,
                                                      &kWboitRevealFormatOption};

class WeightedBlendStrategy : public TileTargetsStrategy {
public:
    WeightedBlendStrategy(const StrategyOptions& options, bool depthPrepass)
        : weight_(*wboit::parseWeight(options.choice(kWboitWeightOption))),
          accumFormat_(*colorFormatNamed(options.choice(kWboitAccumFormatOption))),
          revealFormat_(*colorFormatNamed(options.choice(kWboitRevealFormatOption))),
          prepass_(depthPrepass) {}
    void renderTile(TileWork& work, Image& out) const override;
    // The scratch's float32 accumulation and revealage counted at their formats' sizes: what a
    // GPU's targets of those formats take.
    double bytesPerPixel(std::size_t tileScratch) const override {
        return TileTargetsStrategy::bytesPerPixel(tileScratch) -
               double(bytesPerTexel(ColorFormat::RGBA32F) + bytesPerTexel(ColorFormat::R32F)) +
               double(bytesPerTexel(accumFormat_) + bytesPerTexel(revealFormat_));
    }

protected:
    std::size_t scratchPadding() const override {
        return TileTargets::kPaddingBytes + WeightedTargets::kPaddingBytes;
    }

private:
    WboitWeight weight_;
    ColorFormat accumFormat_, revealFormat_;
    bool prepass_;
};

}  // namespace oitref
