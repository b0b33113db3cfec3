// Shear rate gdot = sqrt(1/2 sum_ij E_ij E_ij) (model.md section 2) on the canonical
// homogeneous flows, against the definition on a general gradient, and batch vs scalar.
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/simd.hpp"
#include "sph/rheology.hpp"

namespace ecc {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

// The definition, summed over all i, j as written.
template <int D>
Real shear_rate_by_definition(const VelocityGradient<D>& g) {
    Real sum = 0;
    for (int i = 0; i < D; ++i) {
        for (int j = 0; j < D; ++j) {
            const Real e = g[i][j] + g[j][i];
            sum += e * e;
        }
    }
    return std::sqrt(sum / 2);
}

// The results below are one or two roundings away from the exact value (a square, a sum of
// two equal squares, a square root): 4 ulp (EXPECT_DOUBLE_EQ).
TEST(ShearRate, SimpleShearGivesTheShearRate) {
    for (const Real gamma : {2.5, -0.75}) {
        // v = (gamma y, 0): dv_x/dy = gamma.
        VelocityGradient<2> g2{};
        g2[0][1] = gamma;
        EXPECT_DOUBLE_EQ(shear_rate<2>(g2), std::abs(gamma));
        // 3D, in each plane: v_i = gamma x_j.
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                if (i != j) {
                    VelocityGradient<3> g3{};
                    g3[i][j] = gamma;
                    EXPECT_DOUBLE_EQ(shear_rate<3>(g3), std::abs(gamma)) << i << j;
                }
            }
        }
    }
}

TEST(ShearRate, PureExtensionGivesTwiceTheStretchRate) {
    for (const Real e : {1.5, -0.2}) {
        // v = (e x, -e y): E_xx = 2e, E_yy = -2e, gdot = sqrt((4e^2 + 4e^2)/2) = 2|e|.
        VelocityGradient<2> g2{};
        g2[0][0] = e;
        g2[1][1] = -e;
        EXPECT_DOUBLE_EQ(shear_rate<2>(g2), 2 * std::abs(e));
        VelocityGradient<3> g3{};
        g3[0][0] = e;
        g3[1][1] = -e;
        EXPECT_DOUBLE_EQ(shear_rate<3>(g3), 2 * std::abs(e));
    }
}

TEST(ShearRate, RigidRotationHasNoShear) {
    // v = omega x r: an antisymmetric gradient, E = 0 exactly (w + (-w) = 0).
    const Real omega = 3.7;
    VelocityGradient<2> g2{};
    g2[0][1] = -omega;
    g2[1][0] = omega;
    EXPECT_EQ(shear_rate<2>(g2), 0.0);
    const Real w[3] = {0.4, -1.1, 2.3}; // rotation vector
    VelocityGradient<3> g3{};           // dv_i/dx_j = -eps_ijk w_k
    g3[0][1] = -w[2];
    g3[1][0] = w[2];
    g3[0][2] = w[1];
    g3[2][0] = -w[1];
    g3[1][2] = -w[0];
    g3[2][1] = w[0];
    EXPECT_EQ(shear_rate<3>(g3), 0.0);
}

template <int D>
VelocityGradient<D> random_gradient(std::mt19937_64& random) {
    std::uniform_real_distribution<Real> entry(-5, 5);
    VelocityGradient<D> g{};
    for (auto& row : g) {
        for (auto& value : row) {
            value = entry(random);
        }
    }
    return g;
}

TEST(ShearRate, EqualsTheDefinitionOnGeneralGradients) {
    // The folded sum (2 sum g_ii^2 + sum_{i<j} E_ij^2) and the full double sum differ only
    // in rounding order: ~10 additions of positive terms, 16 eps relative.
    std::mt19937_64 random(11);
    for (int trial = 0; trial < 1000; ++trial) {
        const auto g2 = random_gradient<2>(random);
        const Real d2 = shear_rate_by_definition<2>(g2);
        EXPECT_NEAR(shear_rate<2>(g2), d2, 16 * eps * d2);
        const auto g3 = random_gradient<3>(random);
        const Real d3 = shear_rate_by_definition<3>(g3);
        EXPECT_NEAR(shear_rate<3>(g3), d3, 16 * eps * d3);
    }
}

TEST(ShearRate, BatchEqualsScalar) {
    // One gradient per lane; the same operations in the same order: 4 eps relative (in case
    // the scalar chain is contracted into FMAs).
    std::mt19937_64 random(12);
    std::array<VelocityGradient<3>, simd::lanes> per_lane{};
    for (auto& g : per_lane) {
        g = random_gradient<3>(random);
    }
    VelocityGradient<3, simd::RealBatch> batched{};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            alignas(64) std::array<Real, simd::lanes> lane_values{};
            for (std::size_t l = 0; l < simd::lanes; ++l) {
                lane_values[l] = per_lane[l][i][j];
            }
            batched[i][j] = simd::RealBatch::load_aligned(lane_values.data());
        }
    }
    alignas(64) std::array<Real, simd::lanes> result{};
    shear_rate<3>(batched).store_aligned(result.data());
    for (std::size_t l = 0; l < simd::lanes; ++l) {
        const Real scalar = shear_rate<3>(per_lane[l]);
        EXPECT_NEAR(result[l], scalar, 4 * eps * scalar) << "lane " << l;
    }
}

} // namespace
} // namespace ecc
