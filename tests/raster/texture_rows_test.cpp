// The rasterizer's texture rows give the bits of sampling one fragment at a time: sampleRow
// (raster/texture_rows.h) against sample() per fragment at every Highway target, on random
// textures of every format and size down to one texel, every sampler, rows of every length, and
// lanes built to break it: coordinates on texel centres and edges, far outside [0, 1], at the
// vector path's limit of 2^22 texels and beyond it, NaN and infinite coordinates and
// derivatives, zero derivatives, LODs from magnified to past the last level.
#include "oit/renderer.h"
#include "raster/simd_target.h"
#include "raster/texture_rows.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace oitref {
namespace {

struct TargetGuard {
    ~TargetGuard() { useSimdTarget(""); }
};

bool sameBits(float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

Texture randomTexture(std::mt19937& rng) {
    const int w = 1 + int(rng() % 23), h = 1 + int(rng() % 17);
    const TexelFormat format = TexelFormat(rng() % 3);
    const bool mipmaps = rng() % 4 != 0;
    if (format == TexelFormat::Float32) {
        std::vector<float> values(std::size_t(w * h * 4));
        for (float& v : values) v = std::uniform_real_distribution<float>(-0.0f, 3.0f)(rng);
        return Texture::fromFloats(w, h, values, mipmaps);
    }
    std::vector<std::uint8_t> codes(std::size_t(w * h * 4));
    for (std::uint8_t& c : codes) c = std::uint8_t(rng() % 256);
    return Texture::fromCodes(w, h, format, codes, mipmaps);
}

Sampler randomSampler(std::mt19937& rng) {
    const auto uniform = [&](float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(rng);
    };
    Sampler s;
    s.magFilter = TexelFilter(rng() % 2);
    s.minFilter = TexelFilter(rng() % 2);
    s.mipmapMode = MipmapMode(rng() % 2);
    s.wrapU = WrapMode(rng() % 3);
    s.wrapV = WrapMode(rng() % 3);
    if (rng() % 3 == 0) s.lodBias = uniform(-2.0f, 2.0f);
    if (rng() % 4 == 0) {
        s.minLod = uniform(0.0f, 2.0f);
        s.maxLod = s.minLod + uniform(0.0f, 3.0f);
    }
    if (rng() % 10 == 0) s.maxLod = 0.25f;  // glTF's filters without mipmaps
    return s;
}

// A coordinate of a lane: anywhere, far outside, on a texel's centre or edge, at the vector
// path's limit, or not finite.
float coordinate(std::mt19937& rng, int size) {
    const float inf = std::numeric_limits<float>::infinity();
    switch (rng() % 12) {
    case 0: return (float(int(rng() % 64) - 20) + 0.5f * float(rng() % 2)) / float(size);
    case 1: return std::uniform_real_distribution<float>(-1e5f, 1e5f)(rng);
    case 2:
        return (rng() % 2 ? 1.0f : -1.0f) * (4194304.0f + float(int(rng() % 5) - 2)) / float(size);
    case 3:
        return rng() % 3 == 0 ? std::numeric_limits<float>::quiet_NaN() : rng() % 2 ? inf : -inf;
    case 4: return -0.0f;
    default: return std::uniform_real_distribution<float>(-3.0f, 4.0f)(rng);
    }
}

float derivative(std::mt19937& rng, int size) {
    switch (rng() % 16) {
    case 0: return 0.0f;
    case 1: return std::numeric_limits<float>::quiet_NaN();
    case 2: return std::numeric_limits<float>::infinity();
    default:
        return std::uniform_real_distribution<float>(-1.0f, 1.0f)(rng) *
               std::exp2(std::uniform_real_distribution<float>(-4.0f, 7.0f)(rng)) / float(size);
    }
}

TEST(TextureRows, EveryTargetGivesTheBitsOfOneSampleAtATime) {
    const TargetGuard restore;
    std::mt19937 rng(0x7e47);
    int compared = 0, rows = 0;
    for (int k = 0; k < 300; ++k) {
        const Texture texture = randomTexture(rng);
        const Sampler sampler = randomSampler(rng);
        TexelRequestRow request;
        request.n = 1 + int(rng() % unsigned(limits::kTileSize));
        for (int j = 0; j < request.n; ++j) {
            const bool usual = rng() % 4 != 0;  // most rows mostly within the vector path
            request.s[j] = usual ? std::uniform_real_distribution<float>(-3.0f, 4.0f)(rng)
                                 : coordinate(rng, texture.width(0));
            request.t[j] = usual ? std::uniform_real_distribution<float>(-3.0f, 4.0f)(rng)
                                 : coordinate(rng, texture.height(0));
            request.dsdx[j] = derivative(rng, texture.width(0));
            request.dtdx[j] = derivative(rng, texture.height(0));
            request.dsdy[j] = derivative(rng, texture.width(0));
            request.dtdy[j] = derivative(rng, texture.height(0));
        }
        std::vector<glm::vec4> want;
        for (int j = 0; j < request.n; ++j)
            want.push_back(sample(texture, sampler, {request.s[j], request.t[j]},
                                  {request.dsdx[j], request.dtdx[j]},
                                  {request.dsdy[j], request.dtdy[j]}));
        for (const std::string& target : simdTargets()) {
            useSimdTarget(target);
            TexelRequestRow row = request;
            TexelRow out;
            sampleRow(texture, sampler, row, out);
            ++rows;
            for (int j = 0; j < request.n; ++j) {
                const glm::vec4 got = out.at(j);
                for (int c = 0; c < 4; ++c)
                    ASSERT_TRUE(sameBits(got[c], want[std::size_t(j)][c]))
                        << target << " texture " << texture.width(0) << "x" << texture.height(0)
                        << " format " << int(texture.format()) << " levels " << texture.levels()
                        << " lane " << j << " st (" << request.s[j] << ", " << request.t[j]
                        << ") d (" << request.dsdx[j] << ", " << request.dtdx[j] << ", "
                        << request.dsdy[j] << ", " << request.dtdy[j] << ") channel " << c << ": "
                        << got[c] << " against " << want[std::size_t(j)][c];
                ++compared;
            }
        }
    }
    std::cout << "[ measured ] texture rows: " << rows << " rows over " << simdTargets().size()
              << " targets, " << compared << " lanes bit-identical to sample()\n";
}

// Textured frames through the pipeline (texture alpha, alpha testing, every role, two sets):
// the same bits at every target and thread count, for strategies of each kind of sink.
TEST(TextureRows, TexturedFramesAreTheSameBitsAtEveryTargetAndThreadCount) {
    const TargetGuard restore;
    const std::vector<std::string> targets = simdTargets();
    for (const char* spec :
         {"particles-textured", "foliage",
          "/usr/share/assimp/models/glTF2/BoxTexcoords-glTF/boxTexcoords.gltf"}) {
        Scene scene = loadScene(spec);
        scene.setResolution(96, 96);
        const std::vector<Draw> draws = scene.draws();
        const FrameInput in = frameInput(scene, 0, draws);
        for (const char* strategy : {"blend-unsorted", "wboit", "peel", "presort-lf", "kbuffer"}) {
            useSimdTarget(targets.front());
            const RenderResult expected =
                render(in, scene.background, strategy, {0, ExecutionMode::TileParallel, {}});
            for (const std::string& target : targets) {
                useSimdTarget(target);
                for (const int threads : {0, 2}) {
                    const RenderResult got = render(in, scene.background, strategy,
                                                    {threads, ExecutionMode::TileParallel, {}});
                    EXPECT_EQ(std::memcmp(got.image.color.data(), expected.image.color.data(),
                                          got.image.color.size() * sizeof(glm::vec4)),
                              0)
                        << spec << " " << strategy << " " << target << " " << threads;
                }
            }
        }
    }
}

}  // namespace
}  // namespace oitref
