// The weight formulas of wboit_weights.h, written once for one fragment and for a vector of
// them: templates over an arithmetic M (wboit_weights.h's ScalarMath, or the Highway lanes of
// oit/framebuffer_rows.cpp, which includes this file inside each SIMD target's namespace so that
// the formulas compile for that target). No include guard, on purpose: it is included once per
// target; include wboit_weights.h instead anywhere else.
// NOLINT(llvm-header-guard)

// x^N by squaring, unrolled at compile time: a short chain of multiplications, and straight-line
// code that the compiler vectorizes over a batch of fragments.
template <int N, class M> typename M::V power(typename M::V x) {
    if constexpr (N == 0)
        return M::k(1.0f);
    else if constexpr (N % 2 == 1)
        return x * power<N - 1, M>(x);
    else
        return power<N / 2, M>(x * x);
}

// min and max written as selects, without branches.
template <class M> typename M::V clampWeight(typename M::V x, typename M::V lo, typename M::V hi) {
    const typename M::V low = M::select(M::less(x, lo), lo, x);
    return M::select(M::less(hi, low), hi, low);
}

template <class M> typename M::V seed001Total(typename M::V depthTerm, typename M::V alpha) {
    const typename M::V a = alpha + M::k(0.01f);
    return clampWeight<M>(depthTerm, M::k(0.01f), M::k(3000.0f)) + a * a * a * a;
}

template <class M> typename M::V mcguireTotal(typename M::V depthTerm, typename M::V alpha) {
    return alpha * clampWeight<M>(depthTerm, M::k(1e-2f), M::k(3e3f));
}

// The weight of a fragment at view depth z (any sign), window depth d, with opacity alpha.
// Divisions by the constants are multiplications by their reciprocals: the weights are a
// heuristic, and a division per term was most of the time of a WBOIT frame.
template <WboitWeight W, class M>
typename M::V weight(typename M::V viewDepth, typename M::V windowDepth, typename M::V alpha) {
    using V = typename M::V;
    const V z = M::absolute(viewDepth);
    const V near = M::k(1.0f) - windowDepth;
    if constexpr (W == WboitWeight::A)
        return seed001Total<M>(
            M::k(100.0f) / (power<2, M>(z * M::k(0.2f)) + power<6, M>(z * M::k(0.005f))), alpha);
    else if constexpr (W == WboitWeight::B)
        return seed001Total<M>(
            M::k(100.0f) / (power<3, M>(z * M::k(0.1f)) + power<6, M>(z * M::k(0.005f))), alpha);
    else if constexpr (W == WboitWeight::C)
        return seed001Total<M>(M::k(100.0f) / power<4, M>(z * M::k(0.005f)), alpha);
    else if constexpr (W == WboitWeight::D)
        return seed001Total<M>(M::k(3e9f) * power<3, M>(near), alpha);
    else if constexpr (W == WboitWeight::Eq7)
        return mcguireTotal<M>(M::k(10.0f) / (M::k(1e-5f) + power<2, M>(z * M::k(0.2f)) +
                                              power<6, M>(z * M::k(0.005f))),
                               alpha);
    else if constexpr (W == WboitWeight::Eq8)
        return mcguireTotal<M>(M::k(10.0f) / (M::k(1e-5f) + power<3, M>(z * M::k(0.1f)) +
                                              power<6, M>(z * M::k(0.005f))),
                               alpha);
    else if constexpr (W == WboitWeight::Eq9)
        return mcguireTotal<M>(M::k(0.03f) / (M::k(1e-5f) + power<4, M>(z * M::k(0.005f))), alpha);
    else {
        const V t = M::k(3e3f) * power<3, M>(near);
        return alpha * M::select(M::atLeast(t, M::k(1e-2f)), t, M::k(1e-2f));  // 1e-2 for NaN
    }
}
