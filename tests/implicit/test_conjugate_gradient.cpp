// The conjugate gradient of the implicit viscous step (solver/conjugate_gradient.hpp) on a
// constructed symmetric positive definite system with a known solution.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "solver/conjugate_gradient.hpp"

namespace ecc {
namespace {

// A = tridiag(-1, c_a, -1) with c_a = 2 + shift + (a mod 7): strictly diagonally dominant,
// so SPD; its eigenvalues lie in [shift, 8 + shift + 2] (Gershgorin): kappa(A) <= 1001 at
// shift 0.01, and the Jacobi-scaled matrix's kappa is below that (<= 401, Gershgorin).
struct Tridiagonal {
    static constexpr int stride = 2; // components per row in the interleaved vectors
    std::size_t n;
    Real shift;
    std::size_t size() const { return n; }
    Real diagonal(std::size_t a) const { return 2 + shift + static_cast<Real>(a % 7); }
    Real inverse_diagonal(std::size_t a) const { return 1 / diagonal(a); }
    // x interleaved: component d of row b at x[2 b + d].
    void row(std::size_t a, const Real* x, std::array<Real, 2>& y) const {
        for (int d = 0; d < 2; ++d) {
            Real s = diagonal(a) * x[2 * a + d];
            if (a > 0) {
                s -= x[2 * (a - 1) + d];
            }
            if (a + 1 < n) {
                s -= x[2 * (a + 1) + d];
            }
            y[d] = s;
        }
    }
};

// The two components of v interleaved, as the system's rows read them.
std::vector<Real> interleaved(const std::array<AlignedVector<Real>, 2>& v) {
    std::vector<Real> out(2 * v[0].size());
    for (std::size_t a = 0; a < v[0].size(); ++a) {
        out[2 * a] = v[0][a];
        out[2 * a + 1] = v[1][a];
    }
    return out;
}

struct Problem {
    Tridiagonal system{10000, 0.01};
    std::array<AlignedVector<Real>, 2> exact, b, x;
    Problem() {
        std::mt19937_64 random(3);
        std::uniform_real_distribution<Real> u(-1, 1);
        for (int d = 0; d < 2; ++d) {
            exact[d].resize(system.n);
            b[d].resize(system.n);
            x[d].assign(system.n, 0);
            for (auto& e : exact[d]) {
                e = u(random);
            }
        }
        std::array<Real, 2> y;
        const std::vector<Real> exact_rows = interleaved(exact);
        for (std::size_t a = 0; a < system.n; ++a) {
            system.row(a, exact_rows.data(), y);
            b[0][a] = y[0];
            b[1][a] = y[1];
        }
    }
    ConjugateGradientResult solve(Real tolerance, int cap) {
        ConjugateGradient<2> cg;
        return cg.solve(system, {b[0].data(), b[1].data()}, {x[0].data(), x[1].data()}, tolerance,
                        cap);
    }
    // sqrt(sum |b - A x|^2 / sum |b|^2), recomputed from x.
    Real true_relative_residual() const {
        Real r2 = 0, b2 = 0;
        std::array<Real, 2> y;
        const std::vector<Real> x_rows = interleaved(x);
        for (std::size_t a = 0; a < system.n; ++a) {
            system.row(a, x_rows.data(), y);
            for (int d = 0; d < 2; ++d) {
                r2 += (b[d][a] - y[d]) * (b[d][a] - y[d]);
                b2 += b[d][a] * b[d][a];
            }
        }
        return std::sqrt(r2 / b2);
    }
};

TEST(ConjugateGradient, ReachesTheToleranceOnAKnownSystem) {
    Problem problem;
    const Real tolerance = 1e-10;
    const auto result = problem.solve(tolerance, 5000);
    ASSERT_TRUE(result.converged);
    EXPECT_LE(result.relative_residual, tolerance);
    // The recursively updated residual stays close to the true one (round-off drift only).
    EXPECT_LE(problem.true_relative_residual(), 10 * tolerance);
    // Error bound: |x - x*| / |x*| <= kappa(A) |r| / |b|.
    const Real kappa = 1001;
    Real error2 = 0, exact2 = 0;
    for (int d = 0; d < 2; ++d) {
        for (std::size_t a = 0; a < problem.system.n; ++a) {
            error2 += std::pow(problem.x[d][a] - problem.exact[d][a], 2);
            exact2 += std::pow(problem.exact[d][a], 2);
        }
    }
    EXPECT_LE(std::sqrt(error2 / exact2), kappa * 10 * tolerance);
    // CG theory: the error in the energy norm falls at least by 2 ((sqrt k - 1)/(sqrt k + 1))^m,
    // the residual by sqrt(k) times that: at most sqrt(k)/2 ln(2 sqrt(k) / tol) iterations.
    EXPECT_LE(result.iterations,
              std::ceil(std::sqrt(kappa) / 2 * std::log(2 * std::sqrt(kappa) / tolerance)));
    EXPECT_GT(result.iterations, 10); // a real solve, not a lucky start
}

TEST(ConjugateGradient, ExactStartZeroRightHandSideAndTheCap) {
    Problem problem;
    problem.x = problem.exact; // the warm start is the solution: nothing to do
    auto result = problem.solve(1e-8, 100);
    EXPECT_TRUE(result.converged);
    EXPECT_EQ(result.iterations, 0);

    for (int d = 0; d < 2; ++d) { // b = 0: x = 0, whatever the start
        problem.b[d].assign(problem.system.n, 0);
    }
    result = problem.solve(1e-8, 100);
    EXPECT_TRUE(result.converged);
    EXPECT_EQ(problem.x[0][17], 0.0);

    Problem capped;
    result = capped.solve(1e-12, 5);
    EXPECT_FALSE(result.converged);
    EXPECT_EQ(result.iterations, 5);
    EXPECT_GT(result.relative_residual, 1e-12);
}

TEST(ConjugateGradient, SameIteratesOnOneAndTwoThreads) {
    auto run = [](int threads) {
        tbb::global_control control(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
        Problem problem;
        problem.solve(1e-9, 5000);
        return problem.x;
    };
    const auto one = run(1), two = run(2);
    for (int d = 0; d < 2; ++d) {
        for (std::size_t a = 0; a < one[d].size(); ++a) {
            ASSERT_EQ(one[d][a], two[d][a]) << a;
        }
    }
}

} // namespace
} // namespace ecc
