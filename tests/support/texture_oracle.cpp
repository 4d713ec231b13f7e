// The specification's sampler for the tests (texture_oracle.h).
#include "texture_oracle.h"

#include <algorithm>
#include <cmath>

namespace oitref::test {

double decodeSrgb(int code) {
    const double c = code / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::vector<OracleLevel> oracleLevels(const Texture& t) {
    std::vector<OracleLevel> levels;
    for (int l = 0; l < t.levels(); ++l) {
        OracleLevel o{t.width(l), t.height(l), {}};
        for (int j = 0; j < o.h; ++j)
            for (int i = 0; i < o.w; ++i) o.texels.push_back(glm::dvec4(t.texel(l, i, j)));
        levels.push_back(std::move(o));
    }
    return levels;
}

int oracleWrap(double i, int size, WrapMode mode) {
    if (mode == WrapMode::ClampToEdge) return int(std::min(std::max(i, 0.0), double(size - 1)));
    if (mode == WrapMode::Repeat) return int(i - double(size) * std::floor(i / double(size)));
    const double period = 2.0 * size;
    const double t = i - period * std::floor(i / period);  // in [0, 2 size)
    return int(t < size ? t : period - 1.0 - t);
}

glm::dvec4 oracleFilter(const OracleLevel& l, const Sampler& s, glm::vec2 st, TexelFilter f) {
    // u as the shader's float arithmetic gives it, so that both pick the same texels.
    const float u = st.x * float(l.w), v = st.y * float(l.h);
    if (f == TexelFilter::Nearest)
        return l.at(oracleWrap(std::floor(double(u)), l.w, s.wrapU),
                    oracleWrap(std::floor(double(v)), l.h, s.wrapV));
    const double x = double(u - 0.5f), y = double(v - 0.5f);
    const double i0 = std::floor(x), j0 = std::floor(y), a = x - i0, b = y - j0;
    glm::dvec4 sum(0.0);
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
            const double weight = (di ? a : 1.0 - a) * (dj ? b : 1.0 - b);
            sum +=
                weight * l.at(oracleWrap(i0 + di, l.w, s.wrapU), oracleWrap(j0 + dj, l.h, s.wrapV));
        }
    return sum;
}

double oracleLod(const OracleLevel& base, const Sampler& s, glm::vec2 dx, glm::vec2 dy) {
    const double rx = std::hypot(double(dx.x) * base.w, double(dx.y) * base.h);
    const double ry = std::hypot(double(dy.x) * base.w, double(dy.y) * base.h);
    const double bias = std::min(std::max(double(s.lodBias), -2.0), 2.0);
    return std::min(std::max(std::log2(std::max(rx, ry)) + bias, double(s.minLod)),
                    double(s.maxLod));
}

glm::dvec4 oracleSample(const std::vector<OracleLevel>& levels, const Sampler& s, glm::vec2 st,
                        double lambda, bool& skip) {
    const double q = double(levels.size() - 1);
    // A lambda clamped to minLod or maxLod is the same value in float and double.
    const bool clamped = lambda == double(s.minLod) || lambda == double(s.maxLod);
    skip = !clamped && std::abs(lambda) < 1e-4;
    if (lambda <= 0.0) return oracleFilter(levels[0], s, st, s.magFilter);
    const double d = std::min(lambda, q);
    if (s.mipmapMode == MipmapMode::Nearest) {
        const double rounded = std::ceil(d + 0.5) - 1.0;
        skip = skip || (!clamped && d < q && std::abs(d + 0.5 - std::round(d + 0.5)) < 1e-4);
        return oracleFilter(levels[std::size_t(rounded)], s, st, s.minFilter);
    }
    const double hi = std::floor(d), delta = d - hi;
    const std::size_t lo = std::size_t(std::min(hi + 1.0, q));
    return (1.0 - delta) * oracleFilter(levels[std::size_t(hi)], s, st, s.minFilter) +
           delta * oracleFilter(levels[lo], s, st, s.minFilter);
}

}  // namespace oitref::test
