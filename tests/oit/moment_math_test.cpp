// Moment-based OIT's mathematics against oracles that share none of its code: the paper's 16-bit
// transforms against their inverse and range, and the transmittance bound against the exact
// transmittance of random fragment sets (the half and unorm16 codes: tests/shading/
// formats_test.cpp).
#include "oit/moment_math.h"
#include "oit/moment_storage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace oitref::moments {
namespace {

// The moments of a distribution of absorbances at depths z_j, normalized, in double.
std::vector<double> normalizedMoments(Basis basis, int n, const std::vector<double>& z,
                                      const std::vector<double>& absorbance, double& b0) {
    const WrappingZone zone = WrappingZone::forAngle(kWrappingZoneAngle);
    std::vector<double> b(std::size_t(2 * n), 0.0);
    b0 = 0.0;
    for (std::size_t j = 0; j < z.size(); ++j) {
        b0 += absorbance[j];
        for (int k = 1; k <= (basis == Basis::Power ? 2 * n : n); ++k) {
            if (basis == Basis::Power) {
                b[std::size_t(k - 1)] += absorbance[j] * std::pow(z[j], k);
            } else {
                const double phase = double(zone.phaseScale) * (z[j] + 1.0) * k;
                b[std::size_t(2 * k - 2)] += absorbance[j] * std::cos(phase);
                b[std::size_t(2 * k - 1)] += absorbance[j] * std::sin(phase);
            }
        }
    }
    for (double& v : b) v /= b0;
    return b;
}

TEST(PowerQuantization, InvertsAndSpreadsEveryDistributionOverTheUnitInterval) {
    for (int n = 2; n <= 4; ++n) {
        // The moments of one point at z: every distribution on [-1, 1] is a mixture of them,
        // and the transform is affine, so its range is that of the points'.
        for (int s = 0; s <= 2000; ++s) {
            const double z = -1.0 + s / 1000.0;
            double b0;
            const std::vector<double> b = normalizedMoments(Basis::Power, n, {z}, {1.0}, b0);
            float in[kMaxReals], q[kMaxReals], back[kMaxReals];
            for (int k = 0; k < 2 * n; ++k) in[k] = float(b[std::size_t(k)]);
            quantizePower(n, in, q);
            dequantizePower(n, q, back);
            for (int k = 0; k < 2 * n; ++k) {
                ASSERT_GE(q[k], -2e-5f) << "n " << n << " z " << z << " k " << k;
                ASSERT_LE(q[k], 1.0f + 2e-5f) << "n " << n << " z " << z << " k " << k;
                ASSERT_NEAR(back[k], in[k], 2e-4f) << "n " << n << " z " << z << " k " << k;
            }
        }
    }
}

struct Configuration {
    Basis basis;
    int n;
    const char* name;
};
constexpr Configuration kConfigurations[] = {
    {Basis::Power, 2, "power4"},        {Basis::Power, 3, "power6"},
    {Basis::Power, 4, "power8"},        {Basis::Trigonometric, 2, "trig2"},
    {Basis::Trigonometric, 3, "trig3"}, {Basis::Trigonometric, 4, "trig4"}};

Bound boundFor(const Configuration& c, float overestimation) {
    Bound b;
    b.basis = c.basis;
    b.n = c.n;
    b.momentBias = momentBias(c.basis, c.n, Storage::Float32);
    b.biasVector = powerBiasVector(c.n, Storage::Float32);
    b.overestimation = overestimation;
    b.zone = WrappingZone::forAngle(kWrappingZoneAngle);
    return b;
}

// Random sets of 1 to 12 fragments on [-1, 1], queried at random depths and at the fragments'
// own: the lower bound (beta 0) never falls below the transmittance in front of the query, the
// upper (beta 1) never rises above the transmittance up to and including it, but for what
// the moment bias moves. And more moments come closer to the truth (MBOIT's claim), measured
// as the mean error of beta = 0.25 against the mean of the two exact transmittances.
TEST(MomentBound, BracketsTheExactTransmittanceAndMoreMomentsComeCloser) {
    std::mt19937 rng(2018);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double meanError[std::size(kConfigurations)] = {};
    double worstViolation[std::size(kConfigurations)] = {};
    int queries = 0;
    for (int set = 0; set < 400; ++set) {
        const int count = 1 + int(unit(rng) * 12);
        std::vector<double> z, absorbance;
        for (int j = 0; j < count; ++j) {
            z.push_back(-0.95 + 1.9 * unit(rng));
            absorbance.push_back(-std::log(1.0 - (0.05 + 0.9 * unit(rng))));
        }
        std::vector<double> at = z;
        for (int q = 0; q < 8; ++q) at.push_back(-1.0 + 2.0 * unit(rng));
        for (double query : at) {
            double inFront = 0.0, upTo = 0.0;
            for (int j = 0; j < count; ++j) {
                if (z[std::size_t(j)] < query) inFront += absorbance[std::size_t(j)];
                if (z[std::size_t(j)] <= query) upTo += absorbance[std::size_t(j)];
            }
            const double truthFront = std::exp(-inFront), truthUpTo = std::exp(-upTo);
            ++queries;
            for (std::size_t c = 0; c < std::size(kConfigurations); ++c) {
                double b0;
                const std::vector<double> b = normalizedMoments(
                    kConfigurations[c].basis, kConfigurations[c].n, z, absorbance, b0);
                float bf[kMaxReals];
                for (std::size_t k = 0; k < b.size(); ++k) bf[k] = float(b[k]);
                const float lower =
                    transmittance(boundFor(kConfigurations[c], 1.0f), float(b0), bf, float(query));
                const float upper =
                    transmittance(boundFor(kConfigurations[c], 0.0f), float(b0), bf, float(query));
                const float middle =
                    transmittance(boundFor(kConfigurations[c], 0.25f), float(b0), bf, float(query));
                ASSERT_TRUE(std::isfinite(lower) && std::isfinite(upper) && std::isfinite(middle))
                    << kConfigurations[c].name << " set " << set << " count " << count << " query "
                    << query << " lower " << lower << " upper " << upper << " middle " << middle;
                worstViolation[c] =
                    std::max({worstViolation[c], lower - truthUpTo, truthFront - upper});
                meanError[c] += std::abs(middle - 0.5 * (truthFront + truthUpTo));
            }
        }
    }
    for (std::size_t c = 0; c < std::size(kConfigurations); ++c) {
        meanError[c] /= queries;
        std::cout << "[ measured ] " << kConfigurations[c].name << ": mean error " << meanError[c]
                  << ", worst bound violation " << worstViolation[c] << "\n";
        // The bounds hold for power moments (measured: up to 1.4e-4, from the bias of power8);
        // the trigonometric ones are bounds on the circle, which the wrapping zone's ramp
        // turns into a heuristic near the wrap (measured: up to 0.28 for trig2), so only their
        // error is compared.
        if (kConfigurations[c].basis == Basis::Power) {
            EXPECT_LT(worstViolation[c], 2e-3) << kConfigurations[c].name;
        }
        if (c % 3 != 0) {
            EXPECT_LT(meanError[c], meanError[c - 1]) << kConfigurations[c].name;
        }
    }
}

// n or fewer fragments: the moments determine the distribution, the canonical one through any
// other depth puts (almost) no weight there, and both bounds meet the exact transmittance, but
// for the moment bias, whose effect grows as fragments and query crowd together. Fragments at
// distinct depths of a grid of step 0.15, queries halfway between: in double with a bias of
// 1e-11 the error is all but zero, which checks the algorithm; in float with the paper's bias
// the rounding is what is left (printed).
TEST(MomentBound, IsExactForAtMostNFragments) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    constexpr int kSlots = 13;  // depths -0.9, -0.75, ..., 0.9
    for (const Configuration& c : kConfigurations) {
        double worstDouble = 0.0, worstFloat = 0.0, worstBias = 0.0;
        for (int set = 0; set < 300; ++set) {
            const int count = 1 + set % c.n;
            std::vector<double> z, absorbance;
            while (int(z.size()) < count) {
                const double slot = -0.9 + 0.15 * int(unit(rng) * kSlots);
                if (std::find(z.begin(), z.end(), slot) != z.end()) continue;
                z.push_back(slot);
                absorbance.push_back(-std::log(1.0 - (0.05 + 0.9 * unit(rng))));
            }
            double b0;
            const std::vector<double> b = normalizedMoments(c.basis, c.n, z, absorbance, b0);
            float bf[kMaxReals];
            for (std::size_t k = 0; k < b.size(); ++k) bf[k] = float(b[k]);
            for (int q = 0; q + 1 < kSlots; ++q) {
                const double query = -0.825 + 0.15 * q;
                double inFront = 0.0;
                for (int j = 0; j < count; ++j)
                    if (z[std::size_t(j)] < query) inFront += absorbance[std::size_t(j)];
                for (float beta : {0.0f, 0.25f, 1.0f}) {
                    Bound exact = boundFor(c, beta);
                    exact.momentBias = 1e-11f;
                    const double t = transmittance(exact, b0, b.data(), query);
                    worstDouble = std::max(worstDouble, std::abs(t - std::exp(-inFront)));
                    const float tf = transmittance(boundFor(c, beta), float(b0), bf, float(query));
                    const double tb = transmittance(boundFor(c, beta), b0, b.data(), query);
                    worstBias = std::max(worstBias, std::abs(tb - std::exp(-inFront)));
                    worstFloat = std::max(worstFloat, std::abs(double(tf) - std::exp(-inFront)));
                }
            }
        }
        std::cout << "[ measured ] " << c.name << ": worst error with at most n fragments "
                  << worstDouble << " in double, " << worstBias
                  << " in double with the paper's bias, " << worstFloat << " in float\n";
        // Measured: at most 1.5e-4 (power8, whose Hankel matrix is the worst conditioned).
        EXPECT_LT(worstDouble, 1e-3) << c.name;
    }
}

// Moments of no distribution (a second moment below the square of the first: negative
// variance), even after the bias: no transmittance, in either precision; n outside 2 ... 4 is
// refused; no wrapping zone is a finite ramp of zero.
TEST(MomentBound, InvalidMomentsHaveNoTransmittance) {
    for (const Configuration& c : kConfigurations) {
        const Bound b = boundFor(c, 0.25f);
        float invalid[kMaxReals] = {0.5f, 0.1f, 0.5f, 0.1f, 0.5f, 0.1f, 0.5f, 0.1f};
        if (c.basis == Basis::Trigonometric) invalid[0] = 1.5f;  // |b_1| > b_0
        EXPECT_TRUE(std::isnan(transmittance(b, 1.0f, invalid, 0.0f))) << c.name;
        double wide[kMaxReals];
        for (int k = 0; k < kMaxReals; ++k) wide[k] = invalid[k];
        EXPECT_TRUE(std::isnan(transmittance(b, 1.0, wide, 0.0))) << c.name;
    }
    Bound five = boundFor(kConfigurations[0], 0.25f);
    five.n = 5;
    const float b[kMaxReals] = {};
    EXPECT_THROW(transmittance(five, 1.0f, b, 0.0f), std::invalid_argument);
    const WrappingZone none = WrappingZone::forAngle(0.0);
    EXPECT_EQ(none.rampScale, 0.0f);
    EXPECT_EQ(none.rampOffset, 0.0f);
    // A default Bound has the paper's zone: depths over phases 0 ... 2 pi - 0.1 pi.
    EXPECT_FLOAT_EQ(Bound{}.zone.phaseScale, float(0.95 * std::numbers::pi));
}

}  // namespace
}  // namespace oitref::moments
