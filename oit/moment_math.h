// The mathematics of moment-based OIT (Münstermann, Krumpen, Klein & Peters 2018, "Moment-Based
// Order-Independent Transparency", Proc. ACM Comput. Graph. Interact. Tech. 1(1)): a pixel's
// absorbance, -ln(1 - alpha) summed over its fragments, seen as a distribution over depth and
// kept as a few of its moments; the transmittance in front of a depth is bounded from them.
//
// A fragment at depth z in [-1, 1] with absorbance A adds A to the zeroth moment b_0 and
// A * basis_k(z) to the others: the power moments z^k, k = 1 ... 2n (4, 6 or 8), or the
// trigonometric moments e^{i k phi(z)}, k = 1 ... n (2, 3 or 4 complex moments), phi
// running from 0 to 2 pi less a wrapping zone. The bound (Peters & Klein 2015, "Moment
// Shadow Mapping", Algorithm 2) takes the moments normalized by b_0 and biased towards a fixed
// valid vector (the moment bias: it keeps the Hankel or Toeplitz matrix positive
// definite despite rounding); it solves the matrix against the basis vector at z, whose
// solution's polynomial has as roots the n other points of support of the canonical
// distribution through z; those in front of z count fully, z itself with the overestimation
// beta (0: the lower bound of the absorbance in front of z, 1: the upper bound; the paper
// uses 0.25). An interpolating polynomial through those weights, dotted with the moments,
// gives the normalized absorbance; the transmittance is exp(-b_0 * absorbance).
//
// The paper's code solves the matrices with an unrolled LDL^T factorization in float, as here,
// and the polynomials in closed form (quadratic, Blinn's cubic, Neumark's quartic); here the
// roots come from Aberth's iteration in double from the float coefficients, which gives the
// same roots up to the closed forms' rounding and no NaN where they lose a root.
#pragma once

#include <array>
#include <numbers>

namespace oitref::moments {

enum class Basis { Power, Trigonometric };

// Largest n: 8 power moments, or 4 trigonometric ones.
inline constexpr int kMaxPoints = 4;
// Real values of the moments beyond b_0: 2n in both bases.
inline constexpr int kMaxReals = 2 * kMaxPoints;

// The wrapping zone of the trigonometric moments: the arc, 0.1 pi as in the paper's code, that
// no depth maps to, where the weight of a root ramps from 0 to 1 so that the circle's
// wrap-around does not count the far surfaces in front of the near ones. An angle of 0 or less
// is no zone (no ramp).
struct WrappingZone {
    float phaseScale = 0.0f;  // phi(z) = phaseScale * (z + 1)
    float rampScale = 0.0f, rampOffset = 0.0f;
    static WrappingZone forAngle(double angle);
};
inline constexpr double kWrappingZoneAngle = 0.1 * std::numbers::pi;

// A monotonic parameter along the unit circle from (1, 0), counter-clockwise; not arc length
// (the paper's circleToParameter: cheaper than an atan2).
float circleParameter(float x, float y);

// The basis at depth z for n points: z, z^2, ..., z^2n (power), or the real and imaginary
// parts of e^{i phi}, e^{2 i phi}, ..., e^{n i phi} (trigonometric), in out[0 ... 2n - 1].
void basisAt(Basis basis, int n, float z, const WrappingZone& zone, float* out);

// What the reconstruction needs besides the moments.
struct Bound {
    Basis basis = Basis::Power;
    int n = 2;
    float momentBias = 0.0f;
    const float* biasVector = nullptr;  // power moments: 2n values (the bias's target)
    float overestimation = 0.25f;
    WrappingZone zone = WrappingZone::forAngle(kWrappingZoneAngle);
};

// The transmittance in front of depth z of a pixel with zeroth moment b0 > 0 and normalized
// moments b[0 ... 2n - 1] (b_k / b_0, in basisAt's layout): exp(-b0 * absorbance), clamped to
// [0, 1]. NaN where the moments are not those of any distribution even after the bias: a
// pivot of the factorization not positive, complex points of support for power moments, or
// two points of support that coincide; the caller decides. Throws std::invalid_argument for n
// outside 2 ... 4.
float transmittance(const Bound& bound, float b0, const float* b, float z);
// The same in double (the bias and the other parameters as given): what the float computation
// would give without its rounding, for measuring that rounding.
double transmittance(const Bound& bound, double b0, const double* b, double z);

}  // namespace oitref::moments
