// The fragments of a triangle whose material reads fragment inputs, gathered in batches for the
// traversal (tile_rasterizer.h): the depth tests as the rows come, then their attributes,
// surfaces and (where the sink lights as it writes) light evaluation a vector at a time, then
// the writes, in the order the fragments came.
#pragma once

#include "fragment_sink.h"
#include "limits.h"
#include "lit_rows.h"
#include "texture_rows.h"

#include <cstdint>
#include <type_traits>

namespace oitref::detail {

// What a triangle whose material reads no fragment input has in place of a ShadedBatch.
struct NoBatch {
    template <class... A> explicit NoBatch(const A&...) {}
};

// The fragments of a triangle whose material reads fragment inputs, a batch of up to a tile's
// row at a time, gathered over its rows so that a thin triangle's short rows fill vectors too:
// the depth tests as the rows come (add), then for the fragments that passed (flush) their
// attributes (AttributeRow), their textures (sampleRow), surfaces, then, where the sink lights
// fragments as it writes them and the model is lit, their light evaluation (lightRow), each a
// vector of fragments at a time; then the writes, in the order the fragments came. A fragment's
// write may follow the tests of later rows: test() and write() touch only their own pixel.
template <class M, class Sink> class ShadedBatch {
public:
    ShadedBatch(std::uint32_t index, const M& material, const FrameGeometry& frame, Sink& sink,
                FragmentInput& in, const DepthKey& key)
        : index_(index), material_(material), frame_(frame), sink_(sink), in_(in), key_(key),
          readsUv1_(readsUvSet(material, 1)), textured_(textured(material)) {}

    // Tests the fragments lo ... hi of a row at tile pixels rowLocal + k (window x0 + k, y).
    void add(int rowLocal, int x0, int y, int lo, int hi, const float* l1, const float* l2,
             const float* depth) {
        if (n_ + (hi - lo + 1) > limits::kTileSize) flush();
        for (int k = lo; k <= hi; ++k) {
            key_.depth = depth[k];
            if (!sink_.test(rowLocal + k, key_)) continue;
            local_[n_] = rowLocal + k;
            x_[n_] = x0 + k;
            y_[n_] = y;
            depth_[n_] = depth[k];
            l1_[n_] = l1[k];
            l2_[n_] = l2[k];
            ++n_;
        }
    }

    void flush();

    std::uint64_t passed = 0, discarded = 0, stored = 0;

private:
    void fill(int j) {
        in_.pixel = {x_[j], y_[j]};
        in_.windowDepth = depth_[j];
        attributes_.input(j, in_);
        if (readsUv1_) in_.uv1 = attributes_.uv1(frame_.triangles[index_], j);
    }
    // Each texture's texels for fragments j < n, into texels_: their quads' coordinates, then
    // sampleRow a vector of fragments at a time (the bits of TextureSlot::sample).
    void sampleTextures(int n) {
        TexelRequestRow request[3];
        for (int j = 0; j < n; ++j) {
            fill(j);
            fillQuads(material_, frame_.triangles[index_], in_);
            forEachTexture(material_, [&](TextureRole r, const TextureSlot& slot) {
                request[std::size_t(r)].set(j, slot.coordinates(in_));
            });
        }
        TexelRow texels;
        forEachTexture(material_, [&](TextureRole r, const TextureSlot& slot) {
            TexelRequestRow& row = request[std::size_t(r)];
            row.n = n;
            sampleRow(*slot.texture, slot.sampler, row, texels);
            for (int j = 0; j < n; ++j) texels_[j].role[std::size_t(r)] = texels.at(j);
        });
    }
    const SampledTexels* sampled(int j) const { return textured_ ? &texels_[j] : nullptr; }

    std::uint32_t index_;
    const M& material_;
    const FrameGeometry& frame_;
    Sink& sink_;
    FragmentInput& in_;
    DepthKey key_;
    bool readsUv1_;  // a texture of the material reads the second coordinate set
    bool textured_;  // the material has textures: flush samples them first (sampleTextures)
    int n_ = 0;
    int local_[limits::kTileSize], x_[limits::kTileSize], y_[limits::kTileSize];
    float depth_[limits::kTileSize], l1_[limits::kTileSize], l2_[limits::kTileSize];
    AttributeRow attributes_;
    SampledTexels texels_[limits::kTileSize];
};

template <class M, class Sink> void ShadedBatch<M, Sink>::flush() {
    const int n = n_;
    if (n == 0) return;
    n_ = 0;
    passed += std::uint64_t(n);
    attributes_.interpolate(frame_.triangles[index_], l1_, l2_, n);
    if (textured_) sampleTextures(n);
    int discardedHere = 0, storedHere = 0;
    const auto write = [&](int j, const Surface& surface, const glm::vec3* radiance) {
        key_.depth = depth_[j];
        if (sink_.write(local_[j], key_,
                        Fragment<M>{in_, surface, material_, frame_, index_, false, l1_[j], l2_[j],
                                    radiance}))
            ++storedHere;
    };
    constexpr bool kLitRows = LightingSink<Sink> && !std::is_same_v<M, UnlitMaterial>;
    if constexpr (!kLitRows) {
        // Nothing to light in between: each surface goes from the callback to the sink.
        for (int j = 0; j < n; ++j) {
            fill(j);
            const Surface surface = evaluateSurface(material_, in_, sampled(j));
            if (discards(material_, surface))
                ++discardedHere;
            else
                write(j, surface, nullptr);
        }
    } else {
        Surface surface[limits::kTileSize];
        LitRow lit;
        RadianceRow radiance;
        int litIndex[limits::kTileSize];
        for (int j = 0; j < n; ++j) {
            fill(j);
            // Field by field: a whole-struct copy of the material's result loaded it in 16-byte
            // pieces while its fields were still in the store buffer, a failed store-to-load
            // forward each (bench/RESULTS.md "Lit fragments in rows").
            const Surface f = evaluateSurface(material_, in_, sampled(j));
            Surface& to = surface[j];
            to.baseColor = f.baseColor;
            to.alpha = f.alpha;
            to.emissive = f.emissive;
            to.normal = f.normal;
            to.roughness = f.roughness;
            to.metallic = f.metallic;
            litIndex[j] = -1;
            if (discards(material_, to) || !sink_.shades(to)) continue;
            litIndex[j] = lit.n;
            lit.push(to, in_.worldPosition);
        }
        if (lit.n > 0) lightRow(material_, lit, *frame_.lights, frame_.eye, radiance);
        for (int j = 0; j < n; ++j) {
            if (discards(material_, surface[j])) {
                ++discardedHere;
                continue;
            }
            fill(j);
            if (litIndex[j] < 0) {
                write(j, surface[j], nullptr);
            } else {
                const glm::vec3 c = radiance.at(litIndex[j]);
                write(j, surface[j], &c);
            }
        }
    }
    discarded += std::uint64_t(discardedHere);
    stored += std::uint64_t(storedHere);
}

}  // namespace oitref::detail
