// Tait EOS (model.md section 3): reference state, the c0 factory, the hydrostatic initial
// density as the inverse of the EOS, and the batch path against the scalar path.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "physics/batch_evaluation.hpp"
#include "sph/equation_of_state.hpp"

namespace ecc {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();
constexpr Real rho0 = 2065;    // model.md section 1
constexpr Real gravity = 9.81; // |g|
constexpr Real fill_height = 0.3;

TaitEquationOfState default_eos() {
    return TaitEquationOfState::from_fill_height(rho0, 10, gravity, fill_height);
}

TEST(TaitEquationOfState, RestDensityHasZeroPressureAndSoundSpeedC0) {
    const TaitEquationOfState eos = default_eos();
    // rho/rho0 = 1 exactly (a correctly rounded division), so both hold exactly.
    EXPECT_EQ(eos.pressure(rho0), 0.0);
    EXPECT_EQ(eos.sound_speed(rho0), eos.c0());
}

TEST(TaitEquationOfState, FactoryGivesC0AndStiffness) {
    const TaitEquationOfState eos = default_eos();
    // c0 = coef_c sqrt(g H_ref), B = rho0 c0^2/7: a few roundings each, so 4 eps relative.
    const Real c0 = 10 * std::sqrt(gravity * fill_height); // 17.155 m/s
    EXPECT_NEAR(eos.c0(), c0, 4 * eps * c0);
    const Real b = rho0 * c0 * c0 / 7;
    EXPECT_NEAR(eos.stiffness(), b, 4 * eps * b);
    EXPECT_EQ(eos.rho0(), rho0);
}

TEST(TaitEquationOfState, PressureAndSoundSpeedFollowTheirPowers) {
    const TaitEquationOfState eos = default_eos();
    // 1 % compression: (1.01^7 - 1) B and 1.01^3 c0; the product chain against std::pow
    // differs by a few ulp of 1.01^7 ~ 1.07, amplified by 1/(1.01^7 - 1) ~ 14: 1e-13.
    const Real rho = 1.01 * rho0;
    const Real x = rho / rho0;
    const Real p = eos.stiffness() * (std::pow(x, 7) - 1);
    EXPECT_NEAR(eos.pressure(rho), p, 1e-13 * p);
    EXPECT_NEAR(eos.sound_speed(rho), eos.c0() * std::pow(x, 3), 1e-15 * eos.c0());
    // Expansion gives tension: P < 0 below rho0 (the free surface's slightly low density).
    EXPECT_LT(eos.pressure(0.999 * rho0), 0.0);
}

TEST(TaitEquationOfState, HydrostaticDensityInvertsTheEos) {
    const TaitEquationOfState eos = default_eos();
    EXPECT_EQ(eos.hydrostatic_density(0, gravity), rho0); // pow(1, 1/7) = 1 exactly

    // Round-off floor: rho carries a few ulp (pow, the product with rho0), and P(rho)
    // amplifies a relative error d of rho into 7 B d; with the division and the six
    // products of x^7 about 16 ulp in all, |dP| <= 16 * 7 B eps = 2.2e-9 Pa at B = 87 kPa.
    const Real floor = 16 * 7 * eos.stiffness() * eps;
    for (int i = 0; i <= 300; ++i) {
        const Real depth = fill_height * i / 300;
        const Real hydrostatic = rho0 * gravity * depth;
        const Real p = eos.pressure(eos.hydrostatic_density(depth, gravity));
        EXPECT_NEAR(p, hydrostatic, floor) << "depth " << depth;
        // From 0.15 m down (P >= 3 kPa) that floor is < 7.2e-13 P, so 1e-12 relative is a
        // guaranteed bound there (the typical error, ~3 ulp of rho, is ~1.5e-13 P).
        if (depth >= 0.15) {
            EXPECT_NEAR(p, hydrostatic, 1e-12 * hydrostatic) << "depth " << depth;
        }
    }
}

TEST(TaitEquationOfState, BatchEqualsScalar) {
    const TaitEquationOfState eos = default_eos();
    constexpr std::size_t n = 64 * simd::lanes;
    std::vector<Real> rho(n);
    for (std::size_t i = 0; i < n; ++i) {
        rho[i] = rho0 * (0.97 + 0.06 * static_cast<Real>(i) / (n - 1));
    }
    // Same operations in the same order; allow 4 ulp in case the compiler contracts the
    // scalar chain into FMAs: 4 eps B absolute for P (it crosses 0), 4 eps relative for c.
    for (std::size_t i = 0; i < n; i += simd::lanes) {
        const auto p = test::evaluate_batch([&](auto r) { return eos.pressure(r); }, i, rho);
        const auto c = test::evaluate_batch([&](auto r) { return eos.sound_speed(r); }, i, rho);
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            EXPECT_NEAR(p[l], eos.pressure(rho[i + l]), 4 * eps * eos.stiffness());
            const Real cs = eos.sound_speed(rho[i + l]);
            EXPECT_NEAR(c[l], cs, 4 * eps * cs);
        }
    }
}

} // namespace
} // namespace ecc
