// Monaghan's (2000) tensile correction in the SPHysics form (model.md section 3): the
// coefficients by pressure sign, the kernel-ratio power, and the batch path against the
// scalar path.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "physics/batch_evaluation.hpp"
#include "sph/kernels.hpp"
#include "sph/tensile_correction.hpp"

namespace ecc {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();
constexpr Real dx = 0.002;   // 2D spacing (model.md section 3)
constexpr Real h = 1.3 * dx; // 2D smoothing length

TEST(TensileCorrection, ParticleCoefficientsFollowThePressureSign) {
    // R_a = 0.2 |P|/rho^2 in tension, 0.01 P/rho^2 in compression, 0 at P = 0; never
    // negative, so the correction only ever repels. rho = 2000: rho^2 = 4e6.
    EXPECT_NEAR(TensileCorrection::particle_coefficient(-100 / 4e6), 5e-6, 4 * eps * 5e-6);
    EXPECT_NEAR(TensileCorrection::particle_coefficient(100 / 4e6), 2.5e-7, 4 * eps * 2.5e-7);
    EXPECT_EQ(TensileCorrection::particle_coefficient(0.0), 0.0);
}

TEST(TensileCorrection, PairTermIsTheFourthPowerOfTheKernelRatio) {
    const CubicSplineKernel<2> w(h);
    const TensileCorrection correction = TensileCorrection::for_kernel(w, dx);
    const Real r_a = 5e-6, r_b = 2.5e-7;
    // At r = dx: f = 1, the term is R_a + R_b (W(dx)/W(dx): 2 roundings, 4 eps).
    EXPECT_NEAR(correction.pair_term(w.value(dx), r_a, r_b), r_a + r_b, 4 * eps * (r_a + r_b));
    // At r = 0: f = W(0)/W(dx) = 1/(1 - 3/2 q^2 + 3/4 q^3), q = dx/h = 1/1.3, so
    // f = 2.203610832497492 and f^4 = 23.57977161894631 (mpmath). 16 eps for the kernel
    // evaluations and the powers.
    EXPECT_NEAR(correction.pair_term(w.value(0.0), r_a, r_b), 23.579771618946306 * (r_a + r_b),
                16 * eps * 23.58 * (r_a + r_b));
    // Beyond the support the kernel, hence the term, is 0.
    EXPECT_EQ(correction.pair_term(w.value(2.01 * h), r_a, r_b), 0.0);
}

TEST(TensileCorrection, BatchEqualsScalar) {
    const CubicSplineKernel<2> w(h);
    const TensileCorrection correction = TensileCorrection::for_kernel(w, dx);
    constexpr std::size_t n = 64 * simd::lanes;
    std::vector<Real> pressure(n), rho(n), r_a(n), w_ab(n), r_b(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Real s = static_cast<Real>(i) / (n - 1);
        pressure[i] = -2000 + 4000 * s; // tension to compression
        rho[i] = 2040 + 50 * s;
        r_a[i] = TensileCorrection::particle_coefficient(pressure[i] / (rho[i] * rho[i]));
        w_ab[i] = w.value(2 * h * s);
        r_b[i] = 1e-6 * (1 - s);
    }
    // Same operations in the same order: 4 eps relative (FMA contraction of the scalar).
    for (std::size_t i = 0; i < n; i += simd::lanes) {
        const auto r = test::evaluate_batch(
            [](auto p, auto d) { return TensileCorrection::particle_coefficient(p / (d * d)); }, i,
            pressure, rho);
        const auto term = test::evaluate_batch(
            [&](auto wb, auto ra, auto rb) { return correction.pair_term(wb, ra, rb); }, i, w_ab,
            r_a, r_b);
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            const std::size_t k = i + l;
            EXPECT_NEAR(r[l], r_a[k], 4 * eps * r_a[k]);
            const Real scalar = correction.pair_term(w_ab[k], r_a[k], r_b[k]);
            EXPECT_NEAR(term[l], scalar, 4 * eps * scalar);
        }
    }
}

} // namespace
} // namespace ecc
