// Weighted blended OIT on the CPU, pass by pass as seed 001 Fig. 3.4 draws it.
//
// The depth pre-pass (seed 001 §3.3) finds each pixel's nearest transparent surface, starting
// from the opaque z-buffer. The seed says only that the pre-pass gives the nearest layer
// "additional weight in the weight function"; oitref evaluates the weight function at the
// fragment's depth behind that nearest surface (view depth z - z_near, window depth
// d - d_near) instead of its depth from the camera, so that the nearest layer always gets the
// largest weight however far from the camera it is: the failure seed 001 Fig. 4.3 shows (far
// smoke given too large a share) is what the pre-pass is for.
#include "wboit.h"

#include <limits>
#include <memory>
#include <stdexcept>

namespace oitref {

WeightedTargets& WeightedTargets::forThisThread() {
    thread_local std::unique_ptr<WeightedTargets> targets = std::make_unique<WeightedTargets>();
    return *targets;
}

namespace {

// The pre-pass: nearest transparent surface in front of the opaque one (depth test and write
// on a second z-buffer; colour writes off).
struct NearestTransparentSink {
    static constexpr bool kViewDepth = true;
    const TileTargets& targets;
    WeightedTargets& weighted;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedes(key, targets.opaque[i]) && key.depth < weighted.nearestWindow[i];
    }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        weighted.nearestWindow[i] = key.depth;
        weighted.nearestView[i] = f.input.viewDepth;
        return true;
    }
};

// The transparent pass: weighted colour and revealage, depth test against the opaque surface,
// no depth write.
template <bool kRelative, WboitWeight kWeight> struct AccumulateSink {
    static constexpr bool kViewDepth = wboit::readsViewDepth(kWeight);
    TileTargets& targets;
    WeightedTargets& weighted;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const { return precedes(key, targets.opaque[i]); }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        const glm::vec4 c = f.shaded().premultiplied();
        float z = f.input.viewDepth, d = key.depth;
        if constexpr (kRelative) {
            z -= weighted.nearestView[i];
            d -= weighted.nearestWindow[i];
        }
        compositing::weightedAccumulate(weighted.accum[i], weighted.revealage[i], c,
                                        wboit::weight<kWeight>(z, d, c.a));
        ++targets.transparentCount[i];
        return true;
    }
};

}  // namespace

void WeightedBlendStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::clearedForThisThread(settings_.background);
    WeightedTargets& weighted = WeightedTargets::forThisThread();
    weighted.accum.fill(glm::vec4(0.0f));
    weighted.revealage.fill(1.0f);
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    if (prepass_) {
        weighted.nearestWindow.fill(std::numeric_limits<float>::infinity());
        weighted.nearestView.fill(0.0f);
        NearestTransparentSink nearest{targets, weighted};
        work.rasterize(nearest);
    }
    wboit::withWeight(options_.weight, [&](auto w) {
        if (prepass_) {
            AccumulateSink<true, w.value> accumulate{targets, weighted};
            work.rasterize(accumulate);
        } else {
            AccumulateSink<false, w.value> accumulate{targets, weighted};
            work.rasterize(accumulate);
        }
    });
    for (int i = 0; i < WeightedTargets::kPixels; ++i)
        targets.color[i] = compositing::weightedResolve(weighted.accum[i], weighted.revealage[i],
                                                        targets.color[i]);
    targets.store(work.rect, out);
}

std::size_t WeightedBlendStrategy::bufferBytes() const {
    return (sizeof(TileTargets) + sizeof(WeightedTargets)) *
           std::size_t(std::max(settings_.threads, 1));
}

namespace wboit {

namespace {

constexpr std::pair<WboitWeight, std::string_view> kNames[] = {
    {WboitWeight::A, "a"},     {WboitWeight::B, "b"},       {WboitWeight::C, "c"},
    {WboitWeight::D, "d"},     {WboitWeight::Eq7, "eq7"},   {WboitWeight::Eq8, "eq8"},
    {WboitWeight::Eq9, "eq9"}, {WboitWeight::Eq10, "eq10"},
};

}  // namespace

std::string_view weightName(WboitWeight w) {
    for (const auto& [value, name] : kNames)
        if (value == w) return name;
    throw std::logic_error("unnamed WBOIT weight");
}

std::optional<WboitWeight> parseWeight(std::string_view name) {
    for (const auto& [value, n] : kNames)
        if (n == name) return value;
    return std::nullopt;
}

}  // namespace wboit

}  // namespace oitref
