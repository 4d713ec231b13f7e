// `stochastic`: stochastic transparency (Enderton, Sintorn, Shirley & Luebke 2010, "Stochastic
// Transparency", I3D), with its alpha correction. Each pixel has S coverage samples
// (--stochastic-samples 8, 16 or 32). A transparent fragment of alpha a covers a random subset
// of about a S of them (stratified: floor(a S + u) for a random u, so each sample is covered
// with probability a), and a pass with the depth test per sample keeps each sample's
// nearest covering fragment: a stochastic depth buffer. The fraction of a pixel's samples whose
// nearest is not in front of a fragment estimates, without bias, the transmittance in front
// of it, prod (1 - a_j) over the fragments j in front. A second pass accumulates every
// fragment's premultiplied colour times that estimate, and the product of (1 - a) (exact); the
// alpha correction scales the estimated colour so that its coverage is the exact one:
//   C = sum(c_i a_i vis_i) * (1 - prod(1 - a)) / sum(a_i vis_i) + prod(1 - a) C_behind.
// Exact for one layer (its only fragment always sees every sample), and the coverage is exact
// always; beyond one layer the noise falls as 1 / sqrt(S)
// (tests/reference/bounded_memory_findings_test.cpp). The uncorrected sum is unbiased; the
// correction divides by an estimate, which leaves a bias that falls as 1 / S ("biased but
// consistent", as the paper says).
//
// The random numbers are a hash of (draw, primitive, pixel, sample): the same fragment makes
// the same mask in every run and on every thread count, so images are bit-identical (a GPU
// would use a per-pixel noise texture or a hash the same way). Memory per pixel: S depth keys
// (12 B each; a GPU's MSAA depth buffer holds S depths, 4 B each) + 24 B of accumulators, plus
// 32 B of TileTargets. Passes: opaque, stochastic depth, accumulation (1 + 2). On a GPU: MSAA
// with a sample mask written by the shader (gl_SampleMask), and additive blending; no
// atomics.
#pragma once

#include "tile_targets.h"

#include <vector>

namespace oitref {

inline constexpr std::string_view kStochasticSampleCounts[] = {"8", "16", "32"};
inline constexpr OptionSpec kStochasticSamplesOption{
    "stochastic-samples",
    "Coverage samples per pixel of stochastic: 8, 16 or 32",
    OptionSpec::Kind::Choice,
    "16",
    0,
    0,
    kStochasticSampleCounts};
inline constexpr const OptionSpec* kStochasticOptions[] = {&kStochasticSamplesOption};

class StochasticStrategy : public TileTargetsStrategy {
public:
    explicit StochasticStrategy(const StrategyOptions& options)
        : samples_(int(options.integer(kStochasticSamplesOption))) {}
    void renderTile(TileWork& work, Image& out) const override;

    // The buffers of one tile: S depth keys per pixel (pixel after pixel) and the
    // accumulators.
    struct Targets {
        std::vector<DepthKey> sampleDepth;
        std::vector<glm::vec4> accum;      // sum of premultiplied colour times visibility
        std::vector<float> accumAlpha;     // sum of alpha times visibility
        std::vector<float> transmittance;  // product of (1 - alpha): the exact coverage
        std::size_t heapBytes() const {
            return vectorBytes(sampleDepth, accum, accumAlpha, transmittance);
        }
    };

private:
    int samples_;
};

}  // namespace oitref
