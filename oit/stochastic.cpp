// Stochastic transparency's coverage masks, its stochastic depth and accumulation passes, and
// the alpha-corrected resolve (stochastic.h).
#include "stochastic.h"

#include <algorithm>
#include <bit>
#include <utility>

namespace oitref {

namespace {

using Targets = StochasticStrategy::Targets;

// SplitMix64's finalizer (Steele, Lea & Flood 2014): a well-mixed 64-bit hash.
std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// The samples a fragment covers, as a mask: a random subset of floor(alpha S + u) of the S (u
// random in [0, 1)), drawn by a partial Fisher-Yates shuffle, so that each sample is covered
// with probability alpha and the samples of one mask are nearly independent (a run of
// neighbouring samples from a random start would do for the first property only: its estimate
// would not improve with S). The random numbers are SplitMix64's sequence seeded by the hash of
// the fragment's draw, primitive and pixel.
std::uint32_t coverageMask(const DepthKey& key, glm::ivec2 pixel, float alpha, int samples) {
    std::uint64_t state =
        mix(mix(std::uint64_t(key.drawIndex) << 32 | key.primitiveIndex) ^
            (std::uint64_t(std::uint32_t(pixel.x)) << 32 | std::uint32_t(pixel.y)));
    const auto next = [&state] { return mix(state += 0x9e3779b97f4a7c15ull); };
    const float u = float(next() >> 40) * 0x1p-24f;  // [0, 1)
    const int count = std::min(samples, int(alpha * float(samples) + u));
    std::uint8_t order[32];
    for (int s = 0; s < samples; ++s) order[s] = std::uint8_t(s);
    std::uint32_t mask = 0;
    for (int j = 0; j < count; ++j) {
        const int pick = j + int(next() % std::uint64_t(samples - j));
        std::swap(order[j], order[pick]);
        mask |= std::uint32_t{1} << order[j];
    }
    return mask;
}

// The pixel coordinates of a tile's local index.
glm::ivec2 pixelOf(const TileRect& rect, int local) {
    return {rect.x0 + local % limits::kTileSize, rect.y0 + local / limits::kTileSize};
}

// Both transparent passes: kDepth keeps each covered sample's nearest fragment; otherwise each
// fragment adds its colour times its estimated visibility, and its (1 - alpha) to the product.
template <bool kDepth> struct StochasticSink : TransparentFragmentSink<StochasticSink<kDepth>> {
    Targets& st;
    const TileRect& rect;
    int samples;

    void add(int i, const DepthKey& key, const glm::vec4& c) {
        DepthKey* depth = &st.sampleDepth[std::size_t(i) * std::size_t(samples)];
        if constexpr (kDepth) {
            for (std::uint32_t m = coverageMask(key, pixelOf(rect, i), c.a, samples); m != 0;
                 m &= m - 1) {
                const int s = std::countr_zero(m);
                if (precedes(key, depth[s])) depth[s] = key;
            }
        } else {
            int visible = 0;  // samples whose nearest is this fragment or behind it
            for (int s = 0; s < samples; ++s) visible += precedes(depth[s], key) ? 0 : 1;
            const float vis = float(visible) / float(samples);
            st.accum[std::size_t(i)] += c * vis;
            st.accumAlpha[std::size_t(i)] += c.a * vis;
            st.transmittance[std::size_t(i)] *= 1.0f - c.a;
            this->targets.composited(i);
        }
    }
};

}  // namespace

void StochasticStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    Targets& st = work.scratch<Targets>();
    const std::size_t pixels = TileTargets::kPixels;
    st.sampleDepth.assign(pixels * std::size_t(samples_), DepthKey::farthest());
    st.accum.assign(pixels, glm::vec4(0.0f));
    st.accumAlpha.assign(pixels, 0.0f);
    st.transmittance.assign(pixels, 1.0f);
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    StochasticSink<true> depth{{targets}, st, work.rect, samples_};
    work.rasterize(depth);
    StochasticSink<false> accumulate{{targets}, st, work.rect, samples_};
    work.rasterize(accumulate);
    for (std::size_t i = 0; i < pixels; ++i) {
        const float t = st.transmittance[i];
        if (!(st.accumAlpha[i] > 0.0f)) continue;  // nothing transparent in front
        const glm::vec4 c = st.accum[i] * ((1.0f - t) / st.accumAlpha[i]);
        targets.color.set(i, glm::vec4(glm::vec3(c), 1.0f - t) + t * targets.color.get(i));
    }
    targets.store(work.rect, out);
}

}  // namespace oitref
