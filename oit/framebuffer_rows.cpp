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

// The per-pixel arrays are padded for one whole vector past their last pixel.
static_assert(HWY_MAX_BYTES / sizeof(float) <= std::size_t(limits::kSimdPad),
              "a vector of this target is longer than the arrays' padding (limits::kSimdPad)");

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

// RowPlane's barycentrics l1 and l2 of the lanes' pixels.
inline VF planeL1(const RowPlane& p, double first) {
    return hn::Mul(edgeValues(p.e1, p.s1, first), hn::Set(DF(), p.invArea));
}
inline VF planeL2(const RowPlane& p, double first) {
    return hn::Mul(edgeValues(p.e2, p.s2, first), hn::Set(DF(), p.invArea));
}

// RowPlane's window depth: clamp(z0 + l1 dz1 + l2 dz2, 0, 1), the clamp as std::clamp's selects.
inline VF planeDepth(const RowPlane& p, VF l1, VF l2) {
    const DF df;
    const VF z = hn::Add(hn::Add(hn::Set(df, p.z0), hn::Mul(l1, hn::Set(df, p.dz1))),
                         hn::Mul(l2, hn::Set(df, p.dz2)));
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    return hn::IfThenElse(z < zero, zero, hn::IfThenElse(one < z, one, z));
}

// precedesWithoutBranches per lane between the fragments' keys (depth, draw, primitive) and the
// keys stored at `depths`, `draws`, `primitives`: fragments in front of the stored keys, or, with
// kStoredFirst, the stored keys in front of the fragments. The index fields break ties only:
// they are loaded only where a lane's depths are equal, which is rare.
template <bool kStoredFirst>
inline MF keyOrder(VF depth, VU draw, VU primitive, const float* depths, const std::uint32_t* draws,
                   const std::uint32_t* primitives) {
    const DF df;
    const DU du;
    const VF stored = hn::LoadU(df, depths);
    const MF nearer = kStoredFirst ? stored < depth : depth < stored;
    const MF equal = depth == stored;
    if (hn::AllFalse(df, equal)) return nearer;
    const VU storedDraw = hn::LoadU(du, draws), storedPrimitive = hn::LoadU(du, primitives);
    const auto tie =
        kStoredFirst
            ? hn::Or(storedDraw < draw, hn::And(storedDraw == draw, storedPrimitive < primitive))
            : hn::Or(draw < storedDraw, hn::And(draw == storedDraw, primitive < storedPrimitive));
    return hn::Or(nearer, hn::And(equal, hn::RebindMask(df, tie)));
}

// The loop of every row kernel: for each vector of the row's fragments, `op` gets its offset k,
// the lanes' barycentrics and window depths (RowPlane's), the fragments' draw and primitive
// index, and the mask of the lanes inside the row; it returns the mask of those that passed,
// which are counted.
template <class Op> int rowLoop(const RowFragments& f, const Op& op) {
    const DF df;
    const DU du;
    const int lanes = int(hn::Lanes(df));
    const VU draw = hn::Set(du, f.drawIndex), primitive = hn::Set(du, f.primitiveIndex);
    int passed = 0;
    for (int k = 0; k < f.n; k += lanes) {
        const double first = double(f.lo + k);
        const VF l1 = planeL1(f.plane, first), l2 = planeL2(f.plane, first);
        const MF inRow = hn::FirstN(df, std::size_t(f.n - k));
        passed += int(
            hn::CountTrue(df, op(k, l1, l2, planeDepth(f.plane, l1, l2), draw, primitive, inRow)));
    }
    return passed;
}

// rowLoop with the depth test against `t`'s keys (precedesWithoutBranches(fragment, stored)),
// then `op` on the lanes that pass.
template <class Op> int testRow(const RowTargets& t, const RowFragments& f, const Op& op) {
    return rowLoop(f, [&](int k, VF, VF, VF depth, VU draw, VU primitive, MF inRow) {
        const MF pass = hn::And(inRow, keyOrder<false>(depth, draw, primitive, t.keyDepth + k,
                                                       t.keyDraw + k, t.keyPrimitive + k));
        op(pass, k, depth, draw, primitive);
        return pass;
    });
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

// Depth peeling's pass (peel.cpp's PeelPassSink): peeled before the fragment, the fragment
// before the candidate.
int PeelRow(const PeelRowTargets& t, const RowFragments& f, std::uint32_t triangle, bool keep) {
    const DU du;
    const VU layer = hn::Set(du, triangle);
    return rowLoop(f, [&](int k, VF, VF, VF depth, VU draw, VU primitive, MF inRow) {
        const MF behindPeeled = keyOrder<true>(depth, draw, primitive, t.peeledDepth + k,
                                               t.peeledDraw + k, t.peeledPrimitive + k);
        const MF beforeNearest = keyOrder<false>(depth, draw, primitive, t.nearestDepth + k,
                                                 t.nearestDraw + k, t.nearestPrimitive + k);
        const MF pass = hn::And(inRow, hn::And(behindPeeled, beforeNearest));
        if (keep) {
            storeWhere(pass, depth, t.nearestDepth + k);
            storeWhere(pass, draw, t.nearestDraw + k);
            storeWhere(pass, primitive, t.nearestPrimitive + k);
            storeWhere(pass, layer, t.layerTriangle + k);
        }
        return pass;
    });
}

// wboit_weights.h's arithmetic on lanes.
struct VectorMath {
    using V = VF;
    static VF k(float c) { return hn::Set(DF(), c); }
    static MF less(VF a, VF b) { return a < b; }
    static MF atLeast(VF a, VF b) { return a >= b; }
    static VF select(MF m, VF a, VF b) { return hn::IfThenElse(m, a, b); }
    static VF absolute(VF x) { return hn::Abs(x); }
};

// The weight formulas, compiled here for this target (they call its always-inline operations).
namespace lanes {
#include "oit/wboit_weights-inl.h"
}  // namespace lanes

// interpolateViewDepth per lane: perspectiveWeights, then the view depth, in their order of
// operations.
inline VF viewDepths(const WboitRowTriangle& tri, VF l1, VF l2) {
    const DF df;
    const VF one = hn::Set(df, 1.0f);
    const VF w1 = hn::Mul(l1, hn::Set(df, tri.invW[1])), w2 = hn::Mul(l2, hn::Set(df, tri.invW[2]));
    const VF w0 = hn::Mul(hn::Sub(hn::Sub(one, l1), l2), hn::Set(df, tri.invW[0]));
    const VF inv = hn::Div(one, hn::Add(hn::Add(w0, w1), w2));
    const VF m1 = hn::Mul(w1, inv), m2 = hn::Mul(w2, inv);
    const VF m0 = hn::Sub(hn::Sub(one, m1), m2);
    return hn::Add(hn::Add(hn::Mul(m0, hn::Set(df, tri.viewDepth[0])),
                           hn::Mul(m1, hn::Set(df, tri.viewDepth[1]))),
                   hn::Mul(m2, hn::Set(df, tri.viewDepth[2])));
}

// wboit-prepass's pre-pass (wboit.cpp's NearestTransparentSink), per lane: in front of the
// opaque key and nearer than the nearest so far, it becomes the nearest (window and view depth).
int NearestRow(const WboitRowTargets& t, const RowFragments& f, const WboitRowTriangle& tri,
               bool keep) {
    const DF df;
    return rowLoop(f, [&](int k, VF l1, VF l2, VF depth, VU draw, VU primitive, MF inRow) {
        const MF inFront = keyOrder<false>(depth, draw, primitive, t.keyDepth + k, t.keyDraw + k,
                                           t.keyPrimitive + k);
        const MF pass =
            hn::And(inRow, hn::And(inFront, depth < hn::LoadU(df, t.nearestWindow + k)));
        if (keep) {
            storeWhere(pass, depth, t.nearestWindow + k);
            storeWhere(pass, viewDepths(tri, l1, l2), t.nearestView + k);
        }
        return pass;
    });
}

// compositing::weightedResolve per lane: behind where no fragment had weight (!(accum.a > 0)),
// else (accum.rgb / accum.a * coverage, coverage) + revealage * behind.
void WboitResolveRow(const WboitRowTargets& t, float* r, float* g, float* b, float* a, int n) {
    const DF df;
    const int lanes = int(hn::Lanes(df));
    const VF one = hn::Set(df, 1.0f);
    const float* const accum[3] = {t.accumR, t.accumG, t.accumB};
    float* const color[3] = {r, g, b};
    for (int k = 0; k < n; k += lanes) {
        const VF weight = hn::LoadU(df, t.accumA + k);
        const MF weighted = hn::And(hn::FirstN(df, std::size_t(n - k)), hn::Zero(df) < weight);
        const VF revealage = hn::LoadU(df, t.revealage + k);
        const VF coverage = hn::Sub(one, revealage);
        for (int c = 0; c < 3; ++c) {
            const VF resolved =
                hn::Add(hn::Mul(hn::Div(hn::LoadU(df, accum[c] + k), weight), coverage),
                        hn::Mul(revealage, hn::LoadU(df, color[c] + k)));
            storeWhere(weighted, resolved, color[c] + k);
        }
        storeWhere(weighted, hn::Add(coverage, hn::Mul(revealage, hn::LoadU(df, a + k))), a + k);
    }
}

// wboit.cpp's AccumulateSink::writeRow, per lane: the barycentrics and depth, the test against
// the opaque key, the view depth (interpolateViewDepth), the weight, weightedAccumulate.
template <WboitWeight W, bool kRelative>
int wboitLoop(const WboitRowTargets& t, const RowFragments& f, const WboitRowTriangle& tri) {
    const DF df;
    const DU du;
    const VF color[4] = {hn::Set(df, f.source.r), hn::Set(df, f.source.g), hn::Set(df, f.source.b),
                         hn::Set(df, f.source.a)};
    const VF transmit = hn::Set(df, 1.0f - f.source.a);
    float* const accum[4] = {t.accumR, t.accumG, t.accumB, t.accumA};
    return rowLoop(f, [&](int k, VF l1, VF l2, VF depth, VU draw, VU primitive, MF inRow) {
        const MF pass = hn::And(inRow, keyOrder<false>(depth, draw, primitive, t.keyDepth + k,
                                                       t.keyDraw + k, t.keyPrimitive + k));
        VF z = viewDepths(tri, l1, l2);
        VF window = depth;
        if constexpr (kRelative) {
            z = hn::Sub(z, hn::LoadU(df, t.nearestView + k));
            window = hn::Sub(depth, hn::LoadU(df, t.nearestWindow + k));
        }
        const VF w = lanes::weight<W, VectorMath>(z, window, color[3]);
        for (int c = 0; c < 4; ++c)
            storeWhere(pass, hn::Add(hn::LoadU(df, accum[c] + k), hn::Mul(color[c], w)),
                       accum[c] + k);
        storeWhere(pass, hn::Mul(hn::LoadU(df, t.revealage + k), transmit), t.revealage + k);
        storeWhere(pass, hn::Add(hn::LoadU(du, t.transparentCount + k), hn::Set(du, 1u)),
                   t.transparentCount + k);
        return pass;
    });
}

int WboitRow(const WboitRowTargets& t, const RowFragments& f, const WboitRowTriangle& tri,
             WboitWeight weight, bool relative) {
    return wboit::withWeight(weight, [&](auto w) {
        return relative ? wboitLoop<w.value, true>(t, f, tri)
                        : wboitLoop<w.value, false>(t, f, tri);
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
HWY_EXPORT(PeelRow);
HWY_EXPORT(WboitRow);
HWY_EXPORT(NearestRow);
HWY_EXPORT(WboitResolveRow);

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

int peelRow(const PeelRowTargets& targets, const RowFragments& fragments, std::uint32_t triangle,
            bool keep) {
    return HWY_DYNAMIC_DISPATCH(PeelRow)(targets, fragments, triangle, keep);
}

int wboitRow(const WboitRowTargets& targets, const RowFragments& fragments,
             const WboitRowTriangle& triangle, WboitWeight weight, bool relative) {
    return HWY_DYNAMIC_DISPATCH(WboitRow)(targets, fragments, triangle, weight, relative);
}

int nearestRow(const WboitRowTargets& targets, const RowFragments& fragments,
               const WboitRowTriangle& triangle, bool keep) {
    return HWY_DYNAMIC_DISPATCH(NearestRow)(targets, fragments, triangle, keep);
}

void wboitResolveRow(const WboitRowTargets& targets, float* r, float* g, float* b, float* a,
                     int n) {
    HWY_DYNAMIC_DISPATCH(WboitResolveRow)(targets, r, g, b, a, n);
}

}  // namespace oitref
#endif  // HWY_ONCE
