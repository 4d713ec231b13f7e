// What a strategy guarantees against the ground truth (its class, declared beside it and named
// by its registry row), and the error bounds that `oitref validate` judges each class by,
// derived from float rounding of a front-to-back or back-to-front composite
// (docs/reference.md "Tolerance classes").
#pragma once

#include <cstdint>

namespace oitref {

// What a strategy guarantees against the ground truth, and so how `oitref validate` judges
// it (docs/reference.md "Tolerance classes"; the bounds are below).
enum class ToleranceClass {
    Exact,  // every pixel within the float rounding of a composite (tolerance::exact)
    // Exact on every pixel whose transparent surfaces in front of the nearest opaque one fit
    // an array of K; deeper pixels are reported apart and fail only under --strict.
    ExactWithinLayers,
    // Within a derived bound: early termination at saturation t, (1 - t) C (plus rounding).
    Bounded,
    Approximate,  // its error figures are reported; regression thresholds live in the tests
};

struct Guarantee {
    ToleranceClass kind = ToleranceClass::Approximate;
    int layers = 0;         // ExactWithinLayers: K
    double saturation = 0;  // Bounded: t
};

}  // namespace oitref

namespace oitref::tolerance {

// The unit roundoff of float: a rounded result is within this relative distance of the exact.
inline constexpr double kUnitRoundoff = 0x1p-24;

// A float composite of n surfaces differs from the exact one by at most (4n + 8) u M per
// channel, M the sum of the magnitudes that enter it (ReferenceResult::magnitude): every
// transmittance in front of surface i carries at most 2i roundings, every term 2 more, the sum
// n, the background 2, the stored result 1, and 4n + 8 leaves room for a strategy that
// composites in another form (alpha accumulated instead of transmittance, or back to front).
// The last term covers transmittances that underflow into float's subnormals.
inline double exact(std::uint32_t layers, double magnitude) {
    return (4.0 * layers + 8.0) * kUnitRoundoff * magnitude + (layers + 1.0) * 0x1p-126;
}

// Early termination at saturation t leaves out only what lies behind the point where the
// composited alpha reaches t: premultiplied colours of at most C (ReferenceResult::brightest; 1
// for alpha) under a transmittance of at most 1 - t (oit/README.md "Early termination").
inline double earlyTermination(double saturation, double brightest) {
    return (1.0 - saturation) * brightest;
}

}  // namespace oitref::tolerance
