// The texture rows (texture_rows.h), once per Highway target: this file includes itself through
// hwy/foreach_target.h, which compiles the HWY_NAMESPACE part for each target. Each step is
// shading/texture.cpp's, over vectors, in its order of operations.
#include "raster/texture_rows.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

// Every target, the scalar emulation included, as raster/lit_rows.cpp: the tests compare their
// bits.
#ifndef HWY_COMPILE_ALL_ATTAINABLE
#define HWY_COMPILE_ALL_ATTAINABLE
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/texture_rows.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace oitref::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

static_assert(HWY_MAX_BYTES / sizeof(float) <= std::size_t(limits::kSimdPad),
              "a vector of this target is longer than the rows' padding (limits::kSimdPad)");

// The vector path's integer arithmetic holds for coordinates below 2^22 texels (floor exact in
// float and int32, quotients within a quarter of the truth) and for textures whose texels
// number below 2^29 (int32 addresses of a float texture's four values).
constexpr float kLargestCoordinate = 4194304.0f;  // 2^22
constexpr std::size_t kLargestTexels = std::size_t(1) << 29;

// The texture's per-level sizes and starts, as int32 tables the lanes gather from.
struct Levels {
    std::vector<std::int32_t> width, height, start;
    explicit Levels(const Texture& t) {
        for (int l = 0; l < t.levels(); ++l) {
            width.push_back(t.width(l));
            height.push_back(t.height(l));
            start.push_back(std::int32_t(t.levelStart(l)));
        }
    }
};

// i mod n in [0, n), n >= 1, |i| <= 2^22 + 1: the float quotient's floor is off by at most one,
// which one step corrects.
VI modulo(VI i, VI n) {
    const DF df;
    const DI di;
    const VI q = hn::ConvertTo(di, hn::Floor(hn::Div(hn::ConvertTo(df, i), hn::ConvertTo(df, n))));
    VI r = hn::Sub(i, hn::Mul(q, n));
    r = hn::IfThenElse(hn::Lt(r, hn::Zero(di)), hn::Add(r, n), r);
    return hn::IfThenElse(hn::Lt(r, n), r, hn::Sub(r, n));
}

// Vulkan "Wrapping Operation" (texture.cpp wrap).
VI wrap(VI i, VI n, WrapMode mode) {
    const DI di;
    const VI one = hn::Set(di, 1);
    switch (mode) {
    case WrapMode::Repeat: return modulo(i, n);
    case WrapMode::MirroredRepeat: {
        const VI m = hn::Sub(modulo(i, hn::Add(n, n)), n);
        const VI mirrored = hn::IfThenElse(hn::Lt(m, hn::Zero(di)), hn::Neg(hn::Add(one, m)), m);
        return hn::Sub(hn::Sub(n, one), mirrored);
    }
    case WrapMode::ClampToEdge: break;
    }
    return hn::Min(hn::Max(i, hn::Zero(di)), hn::Sub(n, one));
}

struct Texels {
    VF r, g, b, a;
};

// Texel k (among all levels) of `t`, converted (Texture::texel).
Texels fetch(const Texture& t, VI k) {
    const DF df;
    const DI di;
    const DU du;
    if (t.format() == TexelFormat::Float32) {
        const VI k4 = hn::ShiftLeft<2>(k);
        const float* v = t.values();
        return {hn::GatherIndex(df, v, k4), hn::GatherIndex(df, v, hn::Add(k4, hn::Set(di, 1))),
                hn::GatherIndex(df, v, hn::Add(k4, hn::Set(di, 2))),
                hn::GatherIndex(df, v, hn::Add(k4, hn::Set(di, 3)))};
    }
    // The words are uint32; int32 gathers read them (the same object's signed type).
    const auto words =
        hn::BitCast(du, hn::GatherIndex(di, reinterpret_cast<const std::int32_t*>(t.words()), k));
    const auto code = [&](auto shifted) {
        return hn::BitCast(di, hn::And(shifted, hn::Set(du, 0xFFu)));
    };
    const float* colour = t.format() == TexelFormat::Srgb8 ? srgb8Table() : unorm8Table();
    const float* unorm = unorm8Table();
    return {hn::GatherIndex(df, colour, code(words)),
            hn::GatherIndex(df, colour, code(hn::ShiftRight<8>(words))),
            hn::GatherIndex(df, colour, code(hn::ShiftRight<16>(words))),
            hn::GatherIndex(df, unorm, code(hn::ShiftRight<24>(words)))};
}

VF lerp(VF x, VF w, VF y) {
    return hn::Add(x, hn::Mul(w, hn::Sub(y, x)));
}
Texels lerp(const Texels& x, VF w, const Texels& y) {
    return {lerp(x.r, w, y.r), lerp(x.g, w, y.g), lerp(x.b, w, y.b), lerp(x.a, w, y.a)};
}
Texels select(MF m, const Texels& x, const Texels& y) {
    return {hn::IfThenElse(m, x.r, y.r), hn::IfThenElse(m, x.g, y.g), hn::IfThenElse(m, x.b, y.b),
            hn::IfThenElse(m, x.a, y.a)};
}

// Vulkan "Texel Nearest Filtering" and "Texel Linear Filtering" on each lane's level
// (texture.cpp filterLevel), the coordinates within the vector path's range.
Texels filterLevels(const Texture& t, const Levels& levels, const Sampler& s, VI level, VF st,
                    VF tt, TexelFilter filter) {
    const DF df;
    const DI di;
    const VI w = hn::GatherIndex(di, levels.width.data(), level);
    const VI h = hn::GatherIndex(di, levels.height.data(), level);
    const VI start = hn::GatherIndex(di, levels.start.data(), level);
    const VF u = hn::Mul(st, hn::ConvertTo(df, w)), v = hn::Mul(tt, hn::ConvertTo(df, h));
    const auto at = [&](VI i, VI j) { return fetch(t, hn::Add(start, hn::Add(hn::Mul(j, w), i))); };
    if (filter == TexelFilter::Nearest)
        return at(wrap(hn::ConvertTo(di, hn::Floor(u)), w, s.wrapU),
                  wrap(hn::ConvertTo(di, hn::Floor(v)), h, s.wrapV));
    const VF half = hn::Set(df, 0.5f);
    const VF u0 = hn::Sub(u, half), v0 = hn::Sub(v, half);
    const VF fu = hn::Floor(u0), fv = hn::Floor(v0);
    const VF a = hn::Sub(u0, fu), b = hn::Sub(v0, fv);
    const VI i0 = hn::ConvertTo(di, fu), j0 = hn::ConvertTo(di, fv);
    const VI one = hn::Set(di, 1);
    const VI ia = wrap(i0, w, s.wrapU), ib = wrap(hn::Add(i0, one), w, s.wrapU);
    const VI ja = wrap(j0, h, s.wrapV), jb = wrap(hn::Add(j0, one), h, s.wrapV);
    const Texels top = lerp(at(ia, ja), a, at(ib, ja));
    const Texels bottom = lerp(at(ia, jb), a, at(ib, jb));
    return lerp(top, b, bottom);
}

// Each lane's filter: magFilter where magnified, minFilter elsewhere.
Texels filterEach(const Texture& t, const Levels& levels, const Sampler& s, VI level, VF st, VF tt,
                  MF magnified) {
    if (s.magFilter == s.minFilter) return filterLevels(t, levels, s, level, st, tt, s.minFilter);
    return select(magnified, filterLevels(t, levels, s, level, st, tt, s.magFilter),
                  filterLevels(t, levels, s, level, st, tt, s.minFilter));
}

void SampleRow(const Texture& texture, const Sampler& sampler, TexelRequestRow& row,
               TexelRow& out) {
    const DF df;
    const DI di;
    const int width = int(hn::Lanes(df));
    for (float* x : {row.s, row.t, row.dsdx, row.dtdx, row.dsdy, row.dtdy})
        std::fill(x + row.n, x + row.n + width, 0.0f);
    const Levels levels(texture);
    const bool vectorTexture = texture.texels() < kLargestTexels &&
                               float(texture.width(0)) < kLargestCoordinate &&
                               float(texture.height(0)) < kLargestCoordinate;
    const VF w0 = hn::Set(df, float(texture.width(0))), h0 = hn::Set(df, float(texture.height(0)));
    const VF bias =
        hn::Set(df, std::clamp(sampler.lodBias, -kMaxSamplerLodBias, kMaxSamplerLodBias));
    const VF minLod = hn::Set(df, sampler.minLod), maxLod = hn::Set(df, sampler.maxLod);
    const VF q = hn::Set(df, float(texture.levels() - 1));
    const VI qi = hn::Set(di, texture.levels() - 1);
    const VF limit = hn::Set(df, kLargestCoordinate);
    HWY_ALIGN float each[HWY_MAX_BYTES / sizeof(float)];
    for (int j = 0; j < row.n; j += width) {
        const VF s = hn::LoadU(df, row.s + j), t = hn::LoadU(df, row.t + j);
        // Beyond the integer arithmetic's range, or not finite: the scalar sampler, lane by lane.
        const MF inRange =
            hn::And(hn::Lt(hn::Mul(hn::Abs(s), w0), limit), hn::Lt(hn::Mul(hn::Abs(t), h0), limit));
        if (!vectorTexture || !hn::AllTrue(df, inRange)) {
            for (int k = j; k < j + width; ++k) {
                const glm::vec4 c =
                    oitref::sample(texture, sampler, {row.s[k], row.t[k]},
                                   {row.dsdx[k], row.dtdx[k]}, {row.dsdy[k], row.dtdy[k]});
                out.r[k] = c.r, out.g[k] = c.g, out.b[k] = c.b, out.a[k] = c.a;
            }
            continue;
        }
        // sampleLod: rho from the derivatives scaled to level 0, log2 lane by lane as std::log2,
        // the bias, then std::min(std::max(lambda, minLod), maxLod); NaN where a rho is.
        const VF ax = hn::Mul(hn::LoadU(df, row.dsdx + j), w0);
        const VF bx = hn::Mul(hn::LoadU(df, row.dtdx + j), h0);
        const VF ay = hn::Mul(hn::LoadU(df, row.dsdy + j), w0);
        const VF by = hn::Mul(hn::LoadU(df, row.dtdy + j), h0);
        const VF rhoX = hn::Sqrt(hn::Add(hn::Mul(ax, ax), hn::Mul(bx, bx)));
        const VF rhoY = hn::Sqrt(hn::Add(hn::Mul(ay, ay), hn::Mul(by, by)));
        hn::Store(hn::IfThenElse(hn::Lt(rhoX, rhoY), rhoY, rhoX), df, each);
        for (int k = 0; k < width; ++k) each[k] = std::log2(each[k]);
        VF lambda = hn::Add(hn::Load(df, each), bias);
        lambda = hn::IfThenElse(hn::Lt(lambda, minLod), minLod, lambda);
        lambda = hn::IfThenElse(hn::Lt(maxLod, lambda), maxLod, lambda);
        lambda = hn::IfThenElse(hn::Or(hn::IsNaN(rhoX), hn::IsNaN(rhoY)),
                                hn::Set(df, std::numeric_limits<float>::quiet_NaN()), lambda);
        // sampleAtLod: level 0 magnified where !(lambda > 0), NaN included; d' = std::min(lambda,
        // q) elsewhere.
        const MF magnified = hn::Not(hn::Gt(lambda, hn::Zero(df)));
        const VF d =
            hn::IfThenElse(magnified, hn::Zero(df), hn::IfThenElse(hn::Lt(q, lambda), q, lambda));
        Texels c;
        if (sampler.mipmapMode == MipmapMode::Nearest) {
            const VI level =
                hn::IfThenElse(hn::RebindMask(di, magnified), hn::Zero(di),
                               hn::Sub(hn::ConvertTo(di, hn::Ceil(hn::Add(d, hn::Set(df, 0.5f)))),
                                       hn::Set(di, 1)));
            c = filterEach(texture, levels, sampler, level, s, t, magnified);
        } else {
            const VF fd = hn::Floor(d);
            const VI hi = hn::ConvertTo(di, fd);
            const VI lo = hn::Min(hn::Add(hi, hn::Set(di, 1)), qi);
            const VF delta = hn::Sub(d, fd);
            const Texels near = filterEach(texture, levels, sampler, hi, s, t, magnified);
            const Texels far = filterEach(texture, levels, sampler, lo, s, t, magnified);
            c = select(magnified, near, lerp(near, delta, far));
        }
        hn::StoreU(c.r, df, out.r + j);
        hn::StoreU(c.g, df, out.g + j);
        hn::StoreU(c.b, df, out.b + j);
        hn::StoreU(c.a, df, out.a + j);
    }
}

}  // namespace oitref::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace oitref {

HWY_EXPORT(SampleRow);

void sampleRow(const Texture& texture, const Sampler& sampler, TexelRequestRow& row,
               TexelRow& out) {
    HWY_DYNAMIC_DISPATCH(SampleRow)(texture, sampler, row, out);
}

}  // namespace oitref
#endif  // HWY_ONCE
