// Monaghan (1992) artificial viscosity (model.md section 3): switching, sign, a
// hand-computed magnitude, symmetry, and the batch path against the scalar path.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "physics/batch_evaluation.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/kernels.hpp"

namespace ecc {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();
constexpr Real dx = 0.002;   // 2D spacing (model.md section 3)
constexpr Real h = 1.3 * dx; // 2D smoothing length

TEST(MonaghanArtificialViscosity, DefaultsToAlphaOneHalf) {
    const MonaghanArtificialViscosity av(h);
    EXPECT_EQ(av.alpha(), 0.5);
    EXPECT_EQ(av.h(), h);
}

TEST(MonaghanArtificialViscosity, VanishesForSeparatingOrTangentialPairs) {
    const MonaghanArtificialViscosity av(h);
    // v_ab . r_ab >= 0: no viscous pressure, exactly.
    EXPECT_EQ(av.pi(+2e-4, 4e-6, 20, 22, 2065, 2085), 0.0);
    EXPECT_EQ(av.pi(0.0, 4e-6, 20, 22, 2065, 2085), 0.0);
}

TEST(MonaghanArtificialViscosity, HandComputedApproachingPair) {
    const MonaghanArtificialViscosity av(h);
    // r_ab = (2 mm, 0), v_ab = (-0.1, 0) m/s: v.r = -2e-4 m^2/s, r^2 = 4e-6 m^2,
    // 0.01 h^2 = 6.76e-8 m^2; rate = -2e-4/4.0676e-6 = -49.16904317042 1/s,
    // mu_ab = h rate = -0.1278395122431 m/s; c_ab = 21 m/s, rho_ab = 2075 kg/m^3;
    // Pi_ab = -0.5 * 21 * mu_ab / 2075 = 6.468987366518e-4 m^5/(kg s^2) (mpmath, 30 digits).
    const Real v_dot_r = -0.1 * 0.002;
    const Real r2 = 0.002 * 0.002;
    // About ten roundings on the way: 16 eps relative.
    EXPECT_NEAR(av.pair_rate(v_dot_r, r2), -49.169043170419903, 16 * eps * 49.17);
    const Real pi = av.pi(v_dot_r, r2, 20, 22, 2065, 2085);
    EXPECT_NEAR(pi, 6.46898736651789575e-4, 16 * eps * 6.47e-4);
    // Positive: an extra pressure that pushes an approaching pair apart.
    EXPECT_GT(pi, 0.0);
    // Linear in alpha.
    EXPECT_NEAR(MonaghanArtificialViscosity(h, 1.0).pi(v_dot_r, r2, 20, 22, 2065, 2085), 2 * pi,
                16 * eps * pi);
}

TEST(MonaghanArtificialViscosity, SymmetricInThePair) {
    // Swapping a and b flips r_ab and v_ab, so v.r is unchanged, and the means are symmetric:
    // Pi_ab = Pi_ba exactly (commutative sums).
    const MonaghanArtificialViscosity av(h);
    EXPECT_EQ(av.pi(-3e-4, 5e-6, 18, 25, 2050, 2090), av.pi(-3e-4, 5e-6, 25, 18, 2090, 2050));
}

TEST(MonaghanArtificialViscosity, FiniteAtZeroSeparation) {
    // The 0.01 h^2 term keeps coincident particles finite: rate = v.r/(0.01 h^2).
    const MonaghanArtificialViscosity av(h);
    EXPECT_NEAR(av.pair_rate(-1e-9, 0.0), -1e-9 / (0.01 * h * h), 4 * eps * 1e-9 / (0.01 * h * h));
}

TEST(MonaghanArtificialViscosity, BatchEqualsScalar) {
    const MonaghanArtificialViscosity av(h);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<Real> component(-0.2, 0.2), distance(0.2 * dx, 2 * h), c(15, 25),
        rho(2000, 2130);
    constexpr std::size_t n = 256 * simd::lanes;
    std::vector<Real> v_dot_r(n), r2(n), c_a(n), c_b(n), rho_a(n), rho_b(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Real r = distance(random);
        r2[i] = r * r;
        v_dot_r[i] = component(random) * r; // both signs
        c_a[i] = c(random);
        c_b[i] = c(random);
        rho_a[i] = rho(random);
        rho_b[i] = rho(random);
    }
    // Same operations in the same order: 4 eps relative (FMA contraction of the scalar).
    for (std::size_t i = 0; i < n; i += simd::lanes) {
        const auto pi = test::evaluate_batch([&](auto... args) { return av.pi(args...); }, i,
                                             v_dot_r, r2, c_a, c_b, rho_a, rho_b);
        const auto rate = test::evaluate_batch(
            [&](auto vr, auto rr) { return av.pair_rate(vr, rr); }, i, v_dot_r, r2);
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            const std::size_t k = i + l;
            const Real scalar = av.pi(v_dot_r[k], r2[k], c_a[k], c_b[k], rho_a[k], rho_b[k]);
            EXPECT_NEAR(pi[l], scalar, 4 * eps * std::abs(scalar));
            if (v_dot_r[k] >= 0) {
                EXPECT_EQ(pi[l], 0.0);
            }
            const Real scalar_rate = av.pair_rate(v_dot_r[k], r2[k]);
            EXPECT_NEAR(rate[l], scalar_rate, 4 * eps * std::abs(scalar_rate));
        }
    }
}

} // namespace
} // namespace ecc
