// The project's own textures (texture_generators.h): each texel a function of its position and
// the parameters, in double, rounded once to its 8-bit code.
#include "texture_generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace oitref {

namespace {

constexpr std::array<std::pair<TexturePattern, std::string_view>, 3> kPatterns{
    {{TexturePattern::Checker, "checker"},
     {TexturePattern::Smoke, "smoke"},
     {TexturePattern::Leaf, "leaf"}}};

// A hash of a lattice point and the seed to [0, 1): SplitMix64's finaliser.
double latticeValue(std::int64_t i, std::int64_t j, std::uint32_t seed) {
    std::uint64_t z = std::uint64_t(i) * 0x9E3779B97F4A7C15ull ^
                      std::uint64_t(j) * 0xC2B2AE3D27D4EB4Full ^ std::uint64_t(seed) << 32;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1p-53;
}

// Value noise on a lattice of `period` cells per side (it tiles), smoothstep-interpolated.
double valueNoise(double x, double y, int period, std::uint32_t seed) {
    const double fx = std::floor(x), fy = std::floor(y);
    const double tx = x - fx, ty = y - fy;
    const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
    const auto at = [&](double i, double j) {
        const std::int64_t a = (std::int64_t(i) % period + period) % period;
        const std::int64_t b = (std::int64_t(j) % period + period) % period;
        return latticeValue(a, b, seed);
    };
    const double top = at(fx, fy) + (at(fx + 1, fy) - at(fx, fy)) * sx;
    const double bottom = at(fx, fy + 1) + (at(fx + 1, fy + 1) - at(fx, fy + 1)) * sx;
    return top + (bottom - top) * sy;
}

// Four octaves of value noise in [0, 1].
double fractalNoise(double u, double v, std::uint32_t seed) {
    double sum = 0, amplitude = 0.5, norm = 0;
    for (int octave = 0, period = 4; octave < 4; ++octave, period *= 2, amplitude *= 0.5) {
        sum += amplitude * valueNoise(u * period, v * period, period, seed + std::uint32_t(octave));
        norm += amplitude;
    }
    return sum / norm;
}

// Straight RGBA in [0, 1] of the pattern at texel centre (u, v) in [0, 1]^2.
std::array<double, 4> texelOf(TexturePattern p, double u, double v, std::uint32_t seed, int cells) {
    switch (p) {
    case TexturePattern::Checker: {
        const bool white = (int(u * cells) + int(v * cells)) % 2 == 0;
        return white ? std::array<double, 4>{1, 1, 1, 1}
                     : std::array<double, 4>{0.5, 0.5, 0.5, 0.25};
    }
    case TexturePattern::Smoke: {
        const double r = std::hypot(u - 0.5, v - 0.5) * 2;
        const double falloff = std::clamp(1 - r, 0.0, 1.0);
        const double n = fractalNoise(u, v, seed);
        const double grey = 0.55 + 0.35 * n;
        return {grey, grey, grey * 0.97,
                std::clamp(falloff * falloff * (0.25 + 1.1 * n), 0.0, 1.0)};
    }
    case TexturePattern::Leaf: {
        // A pointed ellipse along v: half-width 0.42 sin(pi v) around the midrib u = 0.5.
        const double half = 0.42 * std::sin(3.14159265358979323846 * std::clamp(v, 0.0, 1.0));
        const double d = std::abs(u - 0.5);
        const bool inside = v > 0.04 && v < 0.98 && d < half;
        const double vein = d < 0.012 || std::abs(std::fmod(v + d * 0.9, 0.16)) < 0.012 ? 0.7 : 1.0;
        const double shade = (0.75 + 0.25 * fractalNoise(u, v, seed)) * vein;
        return {0.16 * shade, 0.45 * shade, 0.08 * shade, inside ? 1.0 : 0.0};
    }
    }
    return {0, 0, 0, 0};
}

}  // namespace

std::string_view patternName(TexturePattern p) {
    for (const auto& [pattern, name] : kPatterns)
        if (pattern == p) return name;
    return "?";
}

bool patternFromName(std::string_view name, TexturePattern& p) {
    for (const auto& [pattern, n] : kPatterns)
        if (n == name) {
            p = pattern;
            return true;
        }
    return false;
}

std::shared_ptr<const Texture> generateTexture(TexturePattern pattern, int size, std::uint32_t seed,
                                               int cells) {
    size = std::clamp(size, 1, kMaxGeneratedTexture);
    cells = std::max(cells, 1);
    std::vector<std::uint8_t> codes(std::size_t(size) * std::size_t(size) * 4);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const std::array<double, 4> c =
                texelOf(pattern, (i + 0.5) / size, (j + 0.5) / size, seed, cells);
            std::uint8_t* o = &codes[(std::size_t(j) * std::size_t(size) + std::size_t(i)) * 4];
            for (int k = 0; k < 3; ++k) o[k] = encodeSrgb8(c[std::size_t(k)]);
            o[3] = encodeUnorm8(c[3]);
        }
    return std::make_shared<const Texture>(
        Texture::fromCodes(size, size, TexelFormat::Srgb8, std::move(codes), true));
}

}  // namespace oitref
