// Kernel properties: lattice moments (the discrete consistency conditions the SPH sums
// rely on), the SIMD path against the scalar path, and the analytic shape.
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/simd.hpp"
#include "sph/kernels.hpp"

namespace ecc {
namespace {

template <class Kernel, int D>
struct KernelCase {
    using kernel_type = Kernel;
    static constexpr int dimension = D;
};

template <class C>
class KernelTest : public ::testing::Test {};

using KernelCases =
    ::testing::Types<KernelCase<CubicSplineKernel<2>, 2>, KernelCase<CubicSplineKernel<3>, 3>,
                     KernelCase<WendlandC2Kernel<2>, 2>, KernelCase<WendlandC2Kernel<3>, 3>>;
TYPED_TEST_SUITE(KernelTest, KernelCases);

// h/dx as model.md section 3 sets it: 1.3 in 2D, 1.5 in 3D. Except Wendland C2 in 2D:
// at h/dx = 1.3 its lattice errors are 1.05e-2 (sum W) and 2.6e-2 (moment), just past
// the tolerances below, so it is held to them at h/dx = 1.4 (errors 6.7e-3, 9.5e-3);
// 2D cases that choose wendland_c2 should use h_over_dx >= 1.4 (docs/user-guide.md, "Kernels").
template <class Kernel>
constexpr Real h_over_dx(int d) {
    if (d == 3) {
        return 1.5;
    }
    return Kernel::type == KernelType::wendland_c2 ? 1.4 : 1.3;
}

// Moments of the kernel over the lattice points around an interior particle at the
// origin, lattice spacing dx = 1 (the conditions are scale-free), volume V = dx^D.
template <class Kernel, int D>
struct LatticeMoments {
    Real sum_w = 0;
    std::array<Real, D> sum_grad{};
    std::array<std::array<Real, D>, D> sum_moment{};

    explicit LatticeMoments(const Kernel& w) {
        const int reach = static_cast<int>(std::ceil(w.support_radius())) + 1;
        std::array<int, 3> i{};
        for (i[0] = -reach; i[0] <= reach; ++i[0]) {
            for (i[1] = -reach; i[1] <= reach; ++i[1]) {
                for (i[2] = (D == 3 ? -reach : 0); i[2] <= (D == 3 ? reach : 0); ++i[2]) {
                    std::array<Real, D> rb{}; // r_b - r_a
                    Real r2 = 0;
                    for (int d = 0; d < D; ++d) {
                        rb[d] = i[d];
                        r2 += rb[d] * rb[d];
                    }
                    const Real r = std::sqrt(r2);
                    sum_w += w.value(r);
                    const Real f = w.gradient_factor(r);
                    for (int a = 0; a < D; ++a) {
                        const Real grad_a = f * (-rb[a]); // grad_a W_ab = F (r_a - r_b)
                        sum_grad[a] += grad_a;
                        for (int b = 0; b < D; ++b) {
                            sum_moment[b][a] += rb[b] * grad_a;
                        }
                    }
                }
            }
        }
    }
};

TYPED_TEST(KernelTest, LatticeMomentsOfAnInteriorParticle) {
    using Kernel = typename TypeParam::kernel_type;
    constexpr int D = TypeParam::dimension;
    const Real h = h_over_dx<Kernel>(D);
    const Kernel w(h);
    const LatticeMoments<Kernel, D> m(w);

    // Partition of unity: sum V W = 1 to 1e-2 at these h/dx (the lattice quadrature error).
    EXPECT_NEAR(m.sum_w, 1.0, 1e-2);
    for (int a = 0; a < D; ++a) {
        // sum V grad W = 0: exact by the lattice's symmetry, up to round-off (scaled by h).
        EXPECT_NEAR(m.sum_grad[a] * h, 0.0, 1e-6) << "component " << a;
        for (int b = 0; b < D; ++b) {
            // sum V (r_b - r_a) (x) grad_a W = I to 2e-2 (first-order consistency).
            EXPECT_NEAR(m.sum_moment[a][b], a == b ? 1.0 : 0.0, 2e-2) << a << "," << b;
        }
    }
}

TYPED_TEST(KernelTest, SimdEqualsScalarOverTheWholeRange) {
    using Kernel = typename TypeParam::kernel_type;
    const Kernel w(0.013);
    constexpr std::size_t n = 4096;
    std::vector<Real> r(n);
    for (std::size_t i = 0; i < n; ++i) {
        r[i] = 2.5 * w.h() * static_cast<Real>(i) / (n - 1); // q in [0, 2.5]
    }
    for (std::size_t i = 0; i + simd::lanes <= n; i += simd::lanes) {
        const auto rb = simd::RealBatch::load_unaligned(&r[i]);
        alignas(64) std::array<Real, simd::lanes> value{}, grad{};
        w.value(rb).store_aligned(value.data());
        w.gradient_factor(rb).store_aligned(grad.data());
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            const Real vs = w.value(r[i + l]);
            const Real gs = w.gradient_factor(r[i + l]);
            EXPECT_LE(std::abs(value[l] - vs), 1e-6 * std::abs(vs)) << "r = " << r[i + l];
            EXPECT_LE(std::abs(grad[l] - gs), 1e-6 * std::abs(gs)) << "r = " << r[i + l];
        }
    }
}

TYPED_TEST(KernelTest, NormalisedContinuousAndCompactlySupported) {
    using Kernel = typename TypeParam::kernel_type;
    constexpr int D = TypeParam::dimension;
    const Real h = 0.7;
    const Kernel w(h);

    // Integral over the plane/space: 2 pi int W r dr (2D), 4 pi int W r^2 dr (3D).
    // Simpson's rule on 20000 intervals; the kernel is piecewise polynomial, so 1e-9.
    const int n = 20000;
    const Real dr = w.support_radius() / n;
    Real integral = 0;
    for (int i = 0; i <= n; ++i) {
        const Real r = i * dr;
        const Real weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        const Real shell = D == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
        integral += weight * shell * w.value(r);
    }
    integral *= dr / 3;
    EXPECT_NEAR(integral, 1.0, 1e-9);

    // F = (dW/dr)/r against a central difference of W (step 1e-6 h: error ~1e-10).
    for (Real q = 0.05; q < 2.0; q += 0.0137) {
        const Real r = q * h, e = 1e-6 * h;
        const Real derivative = (w.value(r + e) - w.value(r - e)) / (2 * e);
        EXPECT_NEAR(w.gradient_factor(r) * r, derivative, 1e-6 * std::abs(w.value(0)) / h)
            << "q = " << q;
    }
    // Zero at and beyond the support, and nowhere negative inside it.
    EXPECT_NEAR(w.value(2 * h), 0.0, 1e-15);
    EXPECT_EQ(w.value(2.01 * h), 0.0);
    EXPECT_EQ(w.gradient_factor(2.01 * h), 0.0);
    for (Real q = 0; q < 2; q += 0.01) {
        EXPECT_GE(w.value(q * h), 0.0);
        EXPECT_LE(w.gradient_factor(q * h), 0.0);
    }
}

} // namespace
} // namespace ecc
