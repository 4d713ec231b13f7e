// `mboit`: moment-based order-independent transparency (Münstermann, Krumpen, Klein & Peters
// 2018, "Moment-Based Order-Independent Transparency", Proc. ACM Comput. Graph. Interact.
// Tech. 1(1)). Each pixel keeps its transparent fragments' absorbance, -ln(1 - alpha), as a
// distribution over depth, summarized by its zeroth moment b_0 and 4, 6 or 8 power moments
// or 2, 3 or 4 trigonometric ones (--mboit-moments power4 ... trig4; moment_math.h). Passes:
// the opaque one; one that adds every transparent fragment's moments (clamped at an
// absorbance of 10, fragments of alpha below 1e-7 skipped, as in the paper's code); one that
// adds every fragment's premultiplied colour times the transmittance in front of it bounded
// from the moments (--mboit-overestimation beta between the lower and the upper bound); and a
// resolve that normalizes the sum to the exact total coverage:
//   C = (1 - e^-b0) sum(c_i a_i T(z_i)) / sum(a_i T(z_i)) + e^-b0 C_opaque,
// pixels of b_0 < 0.001 (total alpha below 0.1 %) keeping C_opaque, as the paper's resolve
// discards them. Exact for one layer (the normalization), approximate beyond: more moments
// come closer (tests/reference/bounded_memory_findings_test.cpp).
//
// Depth is warped into [-1, 1] as the paper's code does (DepthWarp): the logarithm of the view
// distance across the depth range of the scene in view under a perspective projection (the
// range an engine takes from the scene's bounds: the moments' resolution is spent where the
// surfaces are); view distance across it under an orthographic one, window depth otherwise.
//
// The moments' storage (--mboit-storage float32|half|unorm16, moment_storage.h) is where
// precision hurts: the reconstruction's factorization subtracts nearly equal numbers, so that
// rounding in the stored moments grows into errors of the bound; the paper's moment bias for
// each configuration trades that against blur. A fragment whose moments are not those of any
// distribution all the same (a pivot of the factorization not positive, or complex points of
// support: moment_math.h) has no transmittance; it is left out of the colour sums and counted
// (nonfinite_fragments), as the paper's HLSL leaves out a power-moment fragment (its saturate
// turns the NaN into 0).
// A pixel whose fragments were all left out keeps what is behind them.
//
// Memory per pixel: b_0 in 4 B, 2n moments in 4 B (float32) or 2 B (half, unorm16), the
// colour sum in 16 B (RGBA32F), plus 32 B of TileTargets: 60 to 84 B. On a GPU float32 and
// half need only additive blending; unorm16 reads, normalizes and writes each pixel's moments
// per fragment, which needs pixel synchronization (rasterizer ordered views, fragment-shader
// interlock). Here a tile runs on one thread in draw order: deterministic.
#pragma once

#include "depth_warp.h"
#include "moment_storage.h"
#include "tile_targets.h"

#include <array>
#include <vector>

namespace oitref {

inline constexpr std::string_view kMboitMomentNames[] = {"power4", "power6", "power8",
                                                         "trig2",  "trig3",  "trig4"};
inline constexpr OptionSpec kMboitMomentsOption{
    "mboit-moments",
    "Moments of mboit: power4, power6, power8 (4, 6, 8 power moments) or trig2, trig3, trig4 "
    "(2, 3, 4 trigonometric moments)",
    OptionSpec::Kind::Choice,
    "power4",
    0,
    0,
    kMboitMomentNames};
inline constexpr std::string_view kMboitStorageNames[] = {"float32", "half", "unorm16"};
inline constexpr OptionSpec kMboitStorageOption{
    "mboit-storage",
    "Storage of mboit's moments: float32, half (additive blending into RGBA16F) or unorm16 "
    "(the paper's 16-bit path, which needs pixel synchronization)",
    OptionSpec::Kind::Choice,
    "float32",
    0,
    0,
    kMboitStorageNames};
inline constexpr OptionSpec kMboitOverestimationOption{
    "mboit-overestimation",
    "Overestimation of mboit in [0, 1]: 0 takes the lower bound of the absorbance in front of "
    "a fragment, 1 the upper; the paper's 0.25",
    OptionSpec::Kind::Number,
    "0.25",
    0,
    1};
inline constexpr const OptionSpec* kMboitOptions[] = {&kMboitMomentsOption, &kMboitStorageOption,
                                                      &kMboitOverestimationOption};

// What a moment-based frame counts, per tile.
struct MomentCounters {
    std::uint64_t nonfinite = 0;  // fragments left out: no finite transmittance
    static constexpr auto fields() {
        return std::array{
            CounterField<MomentCounters>{"nonfinite_fragments", &MomentCounters::nonfinite}};
    }
};

class MomentStrategy : public TileTargetsStrategy {
public:
    explicit MomentStrategy(const StrategyOptions& options);
    void beginFrame(const FrameSettings& settings) override;
    void renderTile(TileWork& work, Image& out) const override;
    StrategyReport report() const override;

    // One tile's moments, pixel after pixel: b_0, the 2n others in the storage's type (one of
    // the two vectors), and the colour sums.
    struct Targets {
        std::vector<float> b0;
        std::vector<float> wide;
        std::vector<std::uint16_t> narrow;
        std::vector<glm::vec4> accum;  // sum of premultiplied colour times transmittance
        std::size_t heapBytes() const { return vectorBytes(b0, wide, narrow, accum); }
    };

    // The depth in [-1, 1] the moments see for a fragment at this window depth (DepthWarp).
    float warp(float windowDepth) const;

private:
    template <moments::Storage S> void render(TileWork& work, TileTargets& targets) const;

    moments::Bound bound_;
    moments::Storage storage_;
    DepthWarp warp_;
    mutable PerTileCounters<MomentCounters> counters_;
};

}  // namespace oitref
