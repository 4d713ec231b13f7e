// Moment-based OIT's passes, depth warp and resolve (mboit.h).
#include "mboit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace oitref {

namespace {

using moments::Storage;

// The paper's code clamps a fragment's absorbance here (alpha 1 would give infinity) ...
constexpr float kMaxAbsorbance = 10.0f;
// ... skips fragments this transparent in the moment pass ...
constexpr float kMinAlpha = 1e-7f;
// ... and keeps the opaque colour where the pixel's total absorbance is below -ln(0.999).
constexpr float kMinB0 = 0.00100050033f;

// One tile's moments of storage S, pixel by pixel.
template <Storage S> struct PixelMoments {
    MomentStrategy::Targets& mt;
    int reals;

    moments::Stored<S>* at(int i) const {
        if constexpr (S == Storage::Float32)
            return &mt.wide[std::size_t(i) * std::size_t(reals)];
        else
            return &mt.narrow[std::size_t(i) * std::size_t(reals)];
    }
};

// The moment pass: each fragment's absorbance at its warped depth.
template <Storage S> struct GenerateSink : TransparentFragmentSink<GenerateSink<S>> {
    PixelMoments<S> pixels;
    const MomentStrategy& strategy;
    const moments::Bound& bound;

    void add(int i, const DepthKey& key, const glm::vec4& c) {
        this->targets.composited(i);
        if (c.a < kMinAlpha) return;
        const float absorbance = std::min(-std::log1p(-c.a), kMaxAbsorbance);
        float values[moments::kMaxReals];
        moments::basisAt(bound.basis, bound.n, strategy.warp(key.depth), bound.zone, values);
        moments::accumulate<S>(bound.basis, bound.n, pixels.mt.b0[std::size_t(i)], pixels.at(i),
                               absorbance, values);
    }
};

// The compositing pass: each fragment's colour times the transmittance bounded in front of it.
template <Storage S> struct CompositeSink : TransparentFragmentSink<CompositeSink<S>> {
    PixelMoments<S> pixels;
    const MomentStrategy& strategy;
    const moments::Bound& bound;
    std::uint64_t nonfinite = 0;

    void add(int i, const DepthKey& key, const glm::vec4& c) {
        const float b0 = pixels.mt.b0[std::size_t(i)];
        if (b0 < kMinB0) return;
        float b[moments::kMaxReals];
        moments::normalize<S>(bound.basis, bound.n, b0, pixels.at(i), b);
        const float t = moments::transmittance(bound, b0, b, strategy.warp(key.depth));
        if (!std::isfinite(t)) {
            ++nonfinite;
            return;
        }
        pixels.mt.accum[std::size_t(i)] += c * t;
    }
};

template <class E> E parseChoice(std::span<const std::string_view> names, std::string_view v) {
    return E(std::find(names.begin(), names.end(), v) - names.begin());
}

}  // namespace

MomentStrategy::MomentStrategy(const StrategyOptions& options) {
    const std::string moments = options.choice(kMboitMomentsOption);
    bound_.basis =
        moments.starts_with("power") ? moments::Basis::Power : moments::Basis::Trigonometric;
    const int count = moments.back() - '0';
    bound_.n = bound_.basis == moments::Basis::Power ? count / 2 : count;
    storage_ = parseChoice<Storage>(kMboitStorageNames, options.choice(kMboitStorageOption));
    bound_.momentBias = moments::momentBias(bound_.basis, bound_.n, storage_);
    bound_.biasVector = moments::powerBiasVector(bound_.n, storage_);
    bound_.overestimation = float(options.number(kMboitOverestimationOption));
    bound_.zone = moments::WrappingZone::forAngle(moments::kWrappingZoneAngle);
}

void MomentStrategy::beginFrame(const FrameSettings& settings) {
    TileTargetsStrategy::beginFrame(settings);
    warp_ = DepthWarp(settings.projection, settings.nearestDistance, settings.farthestDistance);
    counters_.reset(
        std::size_t(TileGrid::forViewport(settings.width, settings.height).tileCount()));
}

float MomentStrategy::warp(float windowDepth) const {
    return 2.0f * warp_(windowDepth) - 1.0f;
}

template <Storage S> void MomentStrategy::render(TileWork& work, TileTargets& targets) const {
    Targets& mt = work.scratch<Targets>();
    const std::size_t pixels = TileTargets::kPixels;
    mt.b0.assign(pixels, 0.0f);
    // The other storage's vector is cleared: what it holds is an earlier frame's, not this one's
    // memory.
    if constexpr (S == Storage::Float32) {
        mt.wide.assign(pixels * std::size_t(2 * bound_.n), 0.0f);
        mt.narrow.clear();
    } else {
        mt.narrow.assign(pixels * std::size_t(2 * bound_.n), 0);
        mt.wide.clear();
    }
    mt.accum.assign(pixels, glm::vec4(0.0f));
    const PixelMoments<S> pixelMoments{mt, 2 * bound_.n};
    GenerateSink<S> generate{{targets}, pixelMoments, *this, bound_};
    work.rasterize(generate);
    CompositeSink<S> composite{{targets}, pixelMoments, *this, bound_};
    work.rasterize(composite);
    counters_[std::size_t(work.tileIndex)].nonfinite = composite.nonfinite;
    for (std::size_t i = 0; i < pixels; ++i) {
        const float b0 = mt.b0[i];
        const glm::vec4 sum = mt.accum[i];
        // A pixel whose fragments were all left out (no finite transmittance) keeps what is
        // behind them, as one below the threshold does.
        if (b0 < kMinB0 || !(sum.a > 0.0f)) continue;
        const float t = std::exp(-b0);
        const glm::vec3 front = glm::vec3(sum) * ((1.0f - t) / sum.a);
        targets.color.set(i, glm::vec4(front, 1.0f - t) + t * targets.color.get(i));
    }
}

void MomentStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    switch (storage_) {
    case Storage::Float32: render<Storage::Float32>(work, targets); break;
    case Storage::Half: render<Storage::Half>(work, targets); break;
    case Storage::Unorm16: render<Storage::Unorm16>(work, targets); break;
    }
    targets.store(work.rect, out);
}

StrategyReport MomentStrategy::report() const {
    StrategyReport r;
    const MomentCounters total = counters_.total();
    r.counters = {{"moment_values", double(2 * bound_.n)}};  // real values beside b_0
    r.append(total);
    if (total.nonfinite > 0)
        r.warnings.push_back("mboit: " + std::to_string(total.nonfinite) +
                             " fragments had no finite transmittance (the moments' matrix was "
                             "not positive definite after the bias) and were left out");
    return r;
}

}  // namespace oitref
