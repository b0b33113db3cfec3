// The two kernel-sum loops (scalar, SIMD) on a jittered block: equal to round-off, and
// equal to a brute-force sum over all pairs.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "neighbours/cell_grid.hpp"
#include "sph/kernel_sum.hpp"
#include "sph/kernels.hpp"

namespace ecc {
namespace {

template <int D>
Particles jittered_block(int n, Real dx, unsigned seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<Real> jitter(-0.3 * dx, 0.3 * dx);
    Particles p(D);
    const int total = D == 2 ? n * n : n * n * n;
    for (int k = 0; k < total; ++k) {
        Real x[D];
        int rest = k;
        for (int d = 0; d < D; ++d) {
            x[d] = (rest % n + 0.5) * dx + jitter(random);
            rest /= n;
        }
        p.add(Kind::mortar, x, 1000.0, 1000.0 * std::pow(dx, D));
    }
    return p;
}

template <int D>
void check_kernel_sum(int n) {
    const Real dx = 0.01, h = (D == 2 ? 1.3 : 1.5) * dx;
    Particles p = jittered_block<D>(n, dx, 3);
    const CubicSplineKernel<D> w(h);
    typename CellGrid<D>::Point lower, upper;
    lower.fill(-dx);
    upper.fill((n + 1) * dx);
    CellGrid<D> grid(lower, upper, w.support_radius(), default_neighbour_skin(2 * h));
    grid.build(p);

    std::vector<Real> volume(p.size()), scalar(p.size()), vector(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        volume[i] = p.mass[i] / p.rho[i];
    }
    kernel_sum_scalar(p, grid, w, volume, scalar);
    kernel_sum_simd(p, grid, w, volume, vector);
    for (std::size_t a = 0; a < p.size(); ++a) {
        Real brute = 0;
        for (std::size_t b = 0; b < p.size(); ++b) {
            brute += volume[b] *
                     w.value(std::sqrt(detail::squared_distance<D>(
                         p, static_cast<ParticleIndex>(a), static_cast<ParticleIndex>(b), {})));
        }
        // ~100 positive terms of order 1/100: summation-order round-off is ~1e-15.
        ASSERT_NEAR(scalar[a], brute, 1e-12) << "particle " << a;
        ASSERT_NEAR(vector[a], brute, 1e-12) << "particle " << a;
    }
}

TEST(KernelSum, ScalarSimdAndBruteForceAgree2D) {
    check_kernel_sum<2>(23);
}
TEST(KernelSum, ScalarSimdAndBruteForceAgree3D) {
    check_kernel_sum<3>(11);
}

} // namespace
} // namespace ecc
