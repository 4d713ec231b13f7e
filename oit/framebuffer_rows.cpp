// The framebuffer row kernels (framebuffer_rows.h), once per Highway target: this file includes
// itself through hwy/foreach_target.h, which compiles the HWY_NAMESPACE part for each target.
#include "oit/framebuffer_rows.h"

// Every target, the scalar emulation included, and not only those above the build's baseline:
// the tests compare their bits, and a CPU below the baseline still gets its best.
#ifndef HWY_COMPILE_ALL_ATTAINABLE
#define HWY_COMPILE_ALL_ATTAINABLE
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "oit/framebuffer_rows.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace oitref::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VU = hn::Vec<DU>;
using MF = hn::Mask<DF>;

// p[0 ... lanes) = v where `pass`, unchanged elsewhere. The row's lanes past its last fragment
// fail, and the tile's pixels there belong to this thread: loading and storing them back is safe.
inline void storeWhere(MF pass, VF v, float* p) {
    const DF df;
    hn::StoreU(hn::IfThenElse(pass, v, hn::LoadU(df, p)), df, p);
}
inline void storeWhere(MF pass, VU v, std::uint32_t* p) {
    const DU du;
    hn::StoreU(hn::IfThenElse(hn::RebindMask(du, pass), v, hn::LoadU(du, p)), du, p);
}

// float(e + i s) for the lanes' pixels i = first, first + 1, ...: in double, exact, then rounded
// once to float, as RowPlane::l1 and l2 do (before their multiplication by the inverse area).
inline VF edgeValues(double e, double s, double first) {
    const DF df;
#if HWY_TARGET == HWY_SCALAR
    const hn::Rebind<double, DF> dd;
    return hn::DemoteTo(df, hn::Add(hn::Set(dd, e), hn::Mul(hn::Iota(dd, first), hn::Set(dd, s))));
#else
    // A double vector holds half as many lanes: two of them, each rounded to half a float vector.
    const hn::Half<DF> dh;
    const hn::Rebind<double, decltype(dh)> dd;
    const double half = double(hn::Lanes(dd));
    const auto lower =
        hn::DemoteTo(dh, hn::Add(hn::Set(dd, e), hn::Mul(hn::Iota(dd, first), hn::Set(dd, s))));
    const auto upper = hn::DemoteTo(
        dh, hn::Add(hn::Set(dd, e), hn::Mul(hn::Iota(dd, first + half), hn::Set(dd, s))));
    return hn::Combine(df, upper, lower);
#endif
}

// RowPlane's window depth of the lanes' pixels: clamp(z0 + l1 dz1 + l2 dz2, 0, 1), the clamp as
// std::clamp's selects.
inline VF planeDepths(const RowPlane& p, double first) {
    const DF df;
    const VF invArea = hn::Set(df, p.invArea);
    const VF l1 = hn::Mul(edgeValues(p.e1, p.s1, first), invArea);
    const VF l2 = hn::Mul(edgeValues(p.e2, p.s2, first), invArea);
    const VF z = hn::Add(hn::Add(hn::Set(df, p.z0), hn::Mul(l1, hn::Set(df, p.dz1))),
                         hn::Mul(l2, hn::Set(df, p.dz2)));
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    return hn::IfThenElse(z < zero, zero, hn::IfThenElse(one < z, one, z));
}

// The row loop: the fragments' depths, precedesWithoutBranches(fragment key, stored key) per
// lane, then `op`, which writes the passing lanes at offset k.
template <class Op> int testRow(const RowTargets& t, const RowFragments& f, const Op& op) {
    const DF df;
    const DU du;
    const int lanes = int(hn::Lanes(df));
    const VU draw = hn::Set(du, f.drawIndex), primitive = hn::Set(du, f.primitiveIndex);
    int passed = 0;
    for (int k = 0; k < f.n; k += lanes) {
        const VF depth = planeDepths(f.plane, double(f.lo + k));
        const VF stored = hn::LoadU(df, t.keyDepth + k);
        const VU storedDraw = hn::LoadU(du, t.keyDraw + k);
        const auto tie =
            hn::Or(draw < storedDraw,
                   hn::And(draw == storedDraw, primitive < hn::LoadU(du, t.keyPrimitive + k)));
        const MF pass =
            hn::And(hn::FirstN(df, std::size_t(f.n - k)),
                    hn::Or(depth < stored, hn::And(depth == stored, hn::RebindMask(df, tie))));
        passed += int(hn::CountTrue(df, pass));
        op(pass, k, depth, draw, primitive);
    }
    return passed;
}

// The blends' bookkeeping of a passing fragment: one more transparent fragment, and its key
// where the strategy writes depth.
inline void countAndKey(const RowTargets& t, const RowFragments& f, MF pass, int k, VF depth,
                        VU draw, VU primitive) {
    const DU du;
    storeWhere(pass, hn::Add(hn::LoadU(du, t.transparentCount + k), hn::Set(du, 1u)),
               t.transparentCount + k);
    if (f.writeKeys) {
        storeWhere(pass, depth, t.keyDepth + k);
        storeWhere(pass, draw, t.keyDraw + k);
        storeWhere(pass, primitive, t.keyPrimitive + k);
    }
}

int CountRow(const RowTargets& t, const RowFragments& f) {
    return testRow(t, f, [](MF, int, VF, VU, VU) {});
}

int OpaqueRow(const RowTargets& t, const RowFragments& f) {
    const DF df;
    const VF r = hn::Set(df, f.source.r), g = hn::Set(df, f.source.g), b = hn::Set(df, f.source.b);
    const VF one = hn::Set(df, 1.0f);
    return testRow(t, f, [&](MF pass, int k, VF depth, VU draw, VU primitive) {
        storeWhere(pass, depth, t.keyDepth + k);
        storeWhere(pass, draw, t.keyDraw + k);
        storeWhere(pass, primitive, t.keyPrimitive + k);
        storeWhere(pass, r, t.r + k);
        storeWhere(pass, g, t.g + k);
        storeWhere(pass, b, t.b + k);
        storeWhere(pass, one, t.a + k);
    });
}

// compositing::over(source, colour) = source + (1 - source.a) * colour, per channel.
int OverRow(const RowTargets& t, const RowFragments& f) {
    const DF df;
    const VF transmit = hn::Set(df, 1.0f - f.source.a);
    const VF s[4] = {hn::Set(df, f.source.r), hn::Set(df, f.source.g), hn::Set(df, f.source.b),
                     hn::Set(df, f.source.a)};
    float* const channel[4] = {t.r, t.g, t.b, t.a};
    return testRow(t, f, [&](MF pass, int k, VF depth, VU draw, VU primitive) {
        for (int c = 0; c < 4; ++c)
            storeWhere(pass, hn::Add(s[c], hn::Mul(transmit, hn::LoadU(df, channel[c] + k))),
                       channel[c] + k);
        countAndKey(t, f, pass, k, depth, draw, primitive);
    });
}

// compositing::additive: colour min(colour + source, 1) as glm::min does it ((1 < x) ? 1 : x),
// coverage colour.a + source.a - colour.a * source.a.
int AdditiveRow(const RowTargets& t, const RowFragments& f) {
    const DF df;
    const VF one = hn::Set(df, 1.0f);
    const VF s[3] = {hn::Set(df, f.source.r), hn::Set(df, f.source.g), hn::Set(df, f.source.b)};
    const VF sa = hn::Set(df, f.source.a);
    float* const channel[3] = {t.r, t.g, t.b};
    return testRow(t, f, [&](MF pass, int k, VF depth, VU draw, VU primitive) {
        for (int c = 0; c < 3; ++c) {
            const VF sum = hn::Add(hn::LoadU(df, channel[c] + k), s[c]);
            storeWhere(pass, hn::IfThenElse(one < sum, one, sum), channel[c] + k);
        }
        const VF a = hn::LoadU(df, t.a + k);
        storeWhere(pass, hn::Sub(hn::Add(a, sa), hn::Mul(a, sa)), t.a + k);
        countAndKey(t, f, pass, k, depth, draw, primitive);
    });
}

// compositing::multiplicative: colour * source, coverage kept.
int MultiplicativeRow(const RowTargets& t, const RowFragments& f) {
    const DF df;
    const VF s[3] = {hn::Set(df, f.source.r), hn::Set(df, f.source.g), hn::Set(df, f.source.b)};
    float* const channel[3] = {t.r, t.g, t.b};
    return testRow(t, f, [&](MF pass, int k, VF depth, VU draw, VU primitive) {
        for (int c = 0; c < 3; ++c)
            storeWhere(pass, hn::Mul(hn::LoadU(df, channel[c] + k), s[c]), channel[c] + k);
        countAndKey(t, f, pass, k, depth, draw, primitive);
    });
}

}  // namespace oitref::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <stdexcept>

namespace oitref {

HWY_EXPORT(CountRow);
HWY_EXPORT(OpaqueRow);
HWY_EXPORT(OverRow);
HWY_EXPORT(AdditiveRow);
HWY_EXPORT(MultiplicativeRow);

int blendRow(RowOp op, const RowTargets& targets, const RowFragments& fragments) {
    switch (op) {
    case RowOp::Count: return HWY_DYNAMIC_DISPATCH(CountRow)(targets, fragments);
    case RowOp::Opaque: return HWY_DYNAMIC_DISPATCH(OpaqueRow)(targets, fragments);
    case RowOp::Over: return HWY_DYNAMIC_DISPATCH(OverRow)(targets, fragments);
    case RowOp::Additive: return HWY_DYNAMIC_DISPATCH(AdditiveRow)(targets, fragments);
    case RowOp::Multiplicative: return HWY_DYNAMIC_DISPATCH(MultiplicativeRow)(targets, fragments);
    }
    throw std::logic_error("unknown row operation");
}

std::vector<std::string> simdTargets() {
    std::vector<std::string> names;
    for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
        names.emplace_back(hwy::TargetName(t));
    return names;
}

// Highway numbers its targets best first: the lowest bit is the best.
std::string simdTarget() {
    return simdTargets().front();
}

void useSimdTarget(const std::string& name) {
    std::int64_t chosen = 0;  // 0: Highway's own choice again
    if (!name.empty()) {
        hwy::SetSupportedTargetsForTest(0);
        for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
            if (name == hwy::TargetName(t)) chosen = t;
        if (chosen == 0) throw std::invalid_argument("unknown SIMD target '" + name + "'");
    }
    hwy::SetSupportedTargetsForTest(chosen);
    hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}

}  // namespace oitref
#endif  // HWY_ONCE
