// The moment basis and the transmittance bound of moment-based OIT for 2, 3 and 4 points of
// support, power and trigonometric (moment_math.h).
#include "moment_math.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace oitref::moments {

namespace {

// A complex number with plain formulas: std::complex's operators check for infinities at
// every product, and the shader arithmetic this mirrors does not. R is float, as in a shader,
// or double for the tests' reference.
template <class R> struct Complex { R re = 0, im = 0; };
template <class R> Complex<R> operator-(Complex<R> a, Complex<R> b) {
    return {a.re - b.re, a.im - b.im};
}
template <class R> Complex<R> operator*(Complex<R> a, Complex<R> b) {
    return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <class R> Complex<R> operator*(R s, Complex<R> a) {
    return {s * a.re, s * a.im};
}
template <class R> Complex<R> operator/(Complex<R> a, Complex<R> b) {
    const R d = b.re * b.re + b.im * b.im;
    return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
template <class R> Complex<R> conj(Complex<R> a) {
    return {a.re, -a.im};
}
template <class R> R re(Complex<R> a) {
    return a.re;
}
inline float re(float x) {
    return x;
}
inline double re(double x) {
    return x;
}
inline float conj(float x) {
    return x;
}
inline double conj(double x) {
    return x;
}

// The roots of a[0] + a[1] x + ... + a[N] x^N by Aberth's simultaneous iteration (Aberth 1973),
// in double: from points on the unit circle, off the real axis so that real roots are not
// approached in conjugate pairs, each step corrects every root by Newton's step deflated by
// the others; it stops when no root moves by more than a few units of the last place. Leading
// coefficients below 2^-20 of the largest are roots at infinity, which the canonical
// distribution gives no weight (where the query depth is itself a point of support, the
// solution's top coefficient is zero; a root that far out changes the interpolant by O(1/r),
// so dropping it is the limit, in float and double alike); the finite roots are returned,
// their count in `found`. Non-finite coefficients give NaN roots.
template <int N, class R>
std::array<std::complex<double>, N> roots(const std::array<Complex<R>, N + 1>& a, int& found) {
    using C = std::complex<double>;
    double largest = 0.0;
    for (const Complex<R>& c : a) largest = std::max(largest, double(std::hypot(c.re, c.im)));
    found = 0;
    std::array<std::complex<double>, N> z{};
    if (!std::isfinite(largest)) {
        z.fill(std::numeric_limits<double>::quiet_NaN());
        found = N;
        return z;
    }
    int degree = N;
    while (degree > 0 && !(double(std::hypot(a[degree].re, a[degree].im)) > 0x1p-20 * largest))
        --degree;
    found = degree;
    if (degree == 0) return z;
    std::array<C, N + 1> p{};
    const C lead(a[degree].re, a[degree].im);
    for (int k = 0; k <= degree; ++k) p[k] = C(a[k].re, a[k].im) / lead;
    for (int k = 0; k < degree; ++k)
        z[k] = std::polar(1.0, 0.4 + 2.0 * std::numbers::pi * k / degree);
    for (int iteration = 0; iteration < 64; ++iteration) {
        double moved = 0.0;
        for (int k = 0; k < degree; ++k) {
            C value = p[degree], slope = 0.0;
            for (int j = degree - 1; j >= 0; --j) {
                slope = slope * z[k] + value;
                value = value * z[k] + p[j];
            }
            if (value == 0.0) continue;
            C repulsion = 0.0;
            for (int j = 0; j < degree; ++j)
                if (j != k) repulsion += 1.0 / (z[k] - z[j]);
            const C newton = value / slope;
            const C step = newton / (1.0 - newton * repulsion);
            z[k] -= step;
            moved = std::max(moved, std::abs(step) / std::max(1.0, std::abs(z[k])));
        }
        if (!(moved > 1e-14)) break;
    }
    return z;
}

// The coefficients of the polynomial of degree m - 1 <= N through (x_i, f_i), i < m (the
// coefficients above it zero): Newton's divided differences, then the Newton form multiplied
// out from its innermost factor.
template <int N, class T, class R>
std::array<T, N + 1> interpolate(const std::array<T, N + 1>& x, const std::array<R, N + 1>& f,
                                 int m) {
    std::array<T, N + 1> d;
    for (int i = 0; i < m; ++i) d[i] = T{f[i]};
    for (int order = 1; order < m; ++order)
        for (int i = m - 1; i >= order; --i) d[i] = (d[i] - d[i - 1]) / (x[i] - x[i - order]);
    std::array<T, N + 1> p{};
    p[0] = d[m - 1];
    for (int k = m - 2; k >= 0; --k) {
        // p = p * (X - x_k) + d_k
        for (int j = m - 1 - k; j >= 1; --j) p[j] = p[j - 1] - x[k] * p[j];
        p[0] = d[k] - x[k] * p[0];
    }
    return p;
}

// Solves the Hermitian positive definite M c = v through M = L D L^H (the unrolled
// factorization of the paper's code, in loops): only M's lower triangle is read. False, and c
// unusable, where a pivot is not positive: M is not positive definite, and the moments are not
// those of any distribution (the paper's code goes on and takes the square root of a negative
// number, or returns garbage).
template <int N, class R, class T>
bool solve(const std::array<std::array<T, N + 1>, N + 1>& m, std::array<T, N + 1>& c) {
    std::array<std::array<T, N + 1>, N + 1> l{};
    std::array<R, N + 1> d{};
    for (int j = 0; j <= N; ++j) {
        R dj = re(m[j][j]);
        for (int k = 0; k < j; ++k) dj -= d[k] * re(l[j][k] * conj(l[j][k]));
        if (!(dj > 0)) return false;
        d[j] = dj;
        for (int i = j + 1; i <= N; ++i) {
            T s = m[i][j];
            for (int k = 0; k < j; ++k) s = s - d[k] * (l[i][k] * conj(l[j][k]));
            l[i][j] = (R(1) / dj) * s;
        }
    }
    for (int i = 0; i <= N; ++i)
        for (int k = 0; k < i; ++k) c[i] = c[i] - l[i][k] * c[k];
    for (int i = 0; i <= N; ++i) c[i] = (R(1) / d[i]) * c[i];
    for (int i = N; i >= 0; --i)
        for (int k = i + 1; k <= N; ++k) c[i] = c[i] - conj(l[k][i]) * c[k];
    return true;
}

template <class R> R clampedTransmittance(R b0, R absorbance) {
    const R t = std::exp(-b0 * absorbance);
    return std::isnan(t) ? t : std::clamp(t, R(0), R(1));
}

template <class R> R circleParameterOf(R x, R y) {
    R t = std::abs(y) - std::abs(x);
    t = x < 0 ? 2 - t : t;
    return y < 0 ? 6 - t : t;
}

template <int N, class R> R powerTransmittance(const Bound& bound, R b0, const R* moments, R z) {
    const R bias = bound.momentBias;
    std::array<R, 2 * N + 1> b;
    b[0] = 1;
    for (int k = 0; k < 2 * N; ++k)
        b[k + 1] = moments[k] * (1 - bias) + (bound.biasVector ? R(bound.biasVector[k]) : 0) * bias;
    std::array<std::array<R, N + 1>, N + 1> hankel;
    for (int i = 0; i <= N; ++i)
        for (int j = 0; j <= N; ++j) hankel[i][j] = b[i + j];
    std::array<R, N + 1> v;
    v[0] = 1;
    for (int i = 1; i <= N; ++i) v[i] = v[i - 1] * z;
    std::array<R, N + 1> c = v;
    if (!solve<N, R>(hankel, c)) return std::numeric_limits<R>::quiet_NaN();
    std::array<Complex<R>, N + 1> coefficients;
    for (int i = 0; i <= N; ++i) coefficients[i] = {c[i], 0};
    int found;
    const auto r = roots<N>(coefficients, found);
    std::array<R, N + 1> x, f;
    x[0] = z;
    f[0] = bound.overestimation;
    for (int i = 0; i < found; ++i) {
        // The points of support are real; a complex pair means the moments were not valid
        // after all (the paper's quadratic takes the root of a negative discriminant there).
        if (!(std::abs(r[i].imag()) <= 1e-6 * std::max(1.0, std::abs(r[i])))) {
            return std::numeric_limits<R>::quiet_NaN();
        }
        x[i + 1] = R(r[i].real());
        f[i + 1] = x[i + 1] < z ? 1 : 0;
    }
    const std::array<R, N + 1> p = interpolate<N>(x, f, found + 1);
    R absorbance = 0;
    for (int k = 0; k <= N; ++k) absorbance += p[k] * b[k];
    return clampedTransmittance(b0, absorbance);
}

template <int N, class R>
R trigonometricTransmittance(const Bound& bound, R b0, const R* moments, R z) {
    using C = Complex<R>;
    std::array<C, N + 1> b;
    b[0] = {1, 0};
    const R scale = 1 - R(bound.momentBias);
    for (int k = 0; k < N; ++k) b[k + 1] = {moments[2 * k] * scale, moments[2 * k + 1] * scale};
    // The Toeplitz matrix of the moments (the lower triangle, which solve reads).
    std::array<std::array<C, N + 1>, N + 1> toeplitz{};
    for (int i = 0; i <= N; ++i)
        for (int j = 0; j <= i; ++j) toeplitz[i][j] = b[i - j];
    const R phaseScale = bound.zone.phaseScale;
    const R phase = phaseScale * z + phaseScale;
    const C w{std::cos(phase), std::sin(phase)};
    std::array<C, N + 1> v;
    v[0] = {1, 0};
    for (int i = 1; i <= N; ++i) v[i] = v[i - 1] * w;
    std::array<C, N + 1> c = v;
    if (!solve<N, R>(toeplitz, c)) return std::numeric_limits<R>::quiet_NaN();
    std::array<C, N + 1> coefficients;
    for (int i = 0; i <= N; ++i) coefficients[i] = conj(c[i]);
    int found;
    const auto r = roots<N>(coefficients, found);
    const R depthParameter = circleParameterOf(w.re, w.im);
    std::array<C, N + 1> x;
    std::array<R, N + 1> f;
    x[0] = w;
    f[0] = bound.overestimation;
    for (int i = 0; i < found; ++i) {
        x[i + 1] = {R(r[i].real()), R(r[i].imag())};
        const R rootParameter = circleParameterOf(x[i + 1].re, x[i + 1].im);
        f[i + 1] = (rootParameter < depthParameter ? 1 : 0) +
                   std::clamp(rootParameter * R(bound.zone.rampScale) + R(bound.zone.rampOffset),
                              R(0), R(1));
    }
    const std::array<C, N + 1> p = interpolate<N>(x, f, found + 1);
    R absorbance = 0;
    for (int k = 0; k <= N; ++k) absorbance += re(b[k] * p[k]);
    return clampedTransmittance(b0, absorbance);
}

template <class R> R transmittanceIn(const Bound& bound, R b0, const R* b, R z) {
    if (bound.n < 2 || bound.n > kMaxPoints)
        throw std::invalid_argument("moments: n must be 2, 3 or 4, got " + std::to_string(bound.n));
    const bool power = bound.basis == Basis::Power;
    switch (bound.n) {
    case 2:
        return power ? powerTransmittance<2>(bound, b0, b, z)
                     : trigonometricTransmittance<2>(bound, b0, b, z);
    case 3:
        return power ? powerTransmittance<3>(bound, b0, b, z)
                     : trigonometricTransmittance<3>(bound, b0, b, z);
    default:
        return power ? powerTransmittance<4>(bound, b0, b, z)
                     : trigonometricTransmittance<4>(bound, b0, b, z);
    }
}

}  // namespace

WrappingZone WrappingZone::forAngle(double angle) {
    WrappingZone zone;
    zone.phaseScale = float(std::numbers::pi - 0.5 * angle);
    if (!(angle > 0.0)) return zone;  // no zone: no ramp
    // The ramp runs from the zone's start to the parameter's end, 7 (circleParameter).
    const float begin = circleParameter(float(std::cos(2.0 * std::numbers::pi - angle)),
                                        float(std::sin(2.0 * std::numbers::pi - angle)));
    zone.rampScale = 1.0f / (7.0f - begin);
    zone.rampOffset = 1.0f - 7.0f * zone.rampScale;
    return zone;
}

float circleParameter(float x, float y) {
    return circleParameterOf(x, y);
}

void basisAt(Basis basis, int n, float z, const WrappingZone& zone, float* out) {
    if (basis == Basis::Power) {
        float power = 1.0f;
        for (int k = 0; k < 2 * n; ++k) out[k] = power *= z;
        return;
    }
    const float phase = zone.phaseScale * z + zone.phaseScale;
    const Complex<float> w{std::cos(phase), std::sin(phase)};
    Complex<float> power{1.0f, 0.0f};
    for (int k = 0; k < n; ++k) {
        power = power * w;
        out[2 * k] = power.re;
        out[2 * k + 1] = power.im;
    }
}

float transmittance(const Bound& bound, float b0, const float* b, float z) {
    return transmittanceIn(bound, b0, b, z);
}

double transmittance(const Bound& bound, double b0, const double* b, double z) {
    return transmittanceIn(bound, b0, b, z);
}

}  // namespace oitref::moments
