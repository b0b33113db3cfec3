// The fitting algorithms of `ecc_engine calibrate` on functions whose roots and minima are
// known (calibration/root_search.hpp, calibration/least_squares.hpp), and the exact heaps
// that give its first guesses (measure/bingham_heap.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "calibration/least_squares.hpp"
#include "calibration/root_search.hpp"
#include "measure/bingham_heap.hpp"

namespace ecc::calibration {
namespace {

// A decreasing index, as a spread in tau_B: r(p) = (0.3 p^-0.4 - measured) / sigma.
struct DecreasingIndex {
    double measured = 0.3 * std::pow(120.0, -0.4);
    double sigma = 1e-4;
    int evaluations = 0;
    std::vector<double> operator()(const std::vector<double>& ps) {
        std::vector<double> r;
        for (const double p : ps) {
            r.push_back((0.3 * std::pow(p, -0.4) - measured) / sigma);
            ++evaluations;
        }
        return r;
    }
};

TEST(RootSearch, FindsTheRootOfAMonotoneIndexWithinTheTolerance) {
    for (const int per_round : {1, 2, 3}) {
        DecreasingIndex f;
        const auto evaluate = [&](const std::vector<double>& ps) { return f(ps); };
        const auto start = evaluate({40.0, 400.0});
        const RootResult root =
            refine_root(evaluate, {{40.0, start[0]}, {400.0, start[1]}}, per_round, 0.1, 40);
        EXPECT_TRUE(root.converged) << root.stop;
        EXPECT_LE(std::abs(root.best.r), 0.1);
        // |r| <= 0.1 sigma: |p - 120| <= 0.1 / |dr/dp| (the index is nearly linear there).
        const double slope = 0.3 * -0.4 * std::pow(120.0, -1.4) / f.sigma;
        EXPECT_LE(std::abs(root.best.p - 120), 0.11 / std::abs(slope)) << per_round;
        EXPECT_NEAR(root.slope, slope, 0.05 * std::abs(slope));
        EXPECT_LE(f.evaluations, 30) << per_round;
    }
}

TEST(RootSearch, StopsAtTheEvaluationLimitUnconverged) {
    DecreasingIndex f;
    f.sigma = 1e-12; // a tolerance no run can meet
    const auto evaluate = [&](const std::vector<double>& ps) { return f(ps); };
    const auto start = evaluate({40.0, 400.0});
    const RootResult root = refine_root(evaluate, {{40.0, start[0]}, {400.0, start[1]}}, 2, 0.1, 6);
    EXPECT_FALSE(root.converged);
    EXPECT_EQ(f.evaluations, 2 + 6);
}

TEST(RootSearch, FindBracketTakesTheSignChange) {
    Sample a, b;
    EXPECT_TRUE(find_bracket({{3, -1}, {1, 2}, {2, 0.5}}, a, b));
    EXPECT_EQ(a.p, 2);
    EXPECT_EQ(b.p, 3);
    EXPECT_FALSE(find_bracket({{1, 1}, {2, 0.5}}, a, b));
}

// Two indices of two parameters, nonlinear: r = (g(p) - g(truth)) / sigma.
Eigen::VectorXd two_indices(const Eigen::VectorXd& p) {
    Eigen::VectorXd g(2);
    g << 0.3 * std::pow(p[0], -0.3) - 0.002 * std::sqrt(p[1]),
        0.4 * std::pow(p[0], -0.4) - 0.0005 * p[1];
    return g;
}

TEST(LeastSquares, RecoversTheTruthFromAFarStartWithinTheBounds) {
    Eigen::VectorXd truth(2), start(2), lower(2), upper(2);
    truth << 120, 17;
    start << 250, 50;
    lower << 40, 5;
    upper << 400, 60;
    const double sigma = 1e-4;
    const Eigen::VectorXd measured = two_indices(truth);
    const auto evaluate = [&](const std::vector<Eigen::VectorXd>& points) {
        std::vector<Eigen::VectorXd> r;
        for (const auto& p : points) {
            r.push_back((two_indices(p) - measured) / sigma);
        }
        return r;
    };
    const LeastSquaresResult fit =
        bounded_least_squares(evaluate, start, lower, upper, 0.1, 0.02, 60);
    ASSERT_TRUE(fit.converged) << fit.stop;
    EXPECT_LE(fit.r.cwiseAbs().maxCoeff(), 0.1);
    // |r_i| <= 0.1 moves p_k by at most 0.1 sqrt(2) of its standard error (linearised).
    for (int k = 0; k < 2; ++k) {
        EXPECT_LE(std::abs(fit.p[k] - truth[k]), 0.3 * fit.standard_error[k]) << k;
    }
    // The standard errors are those of the linear model at the fit: sqrt(diag((J^T J)^-1)).
    Eigen::MatrixXd J(2, 2);
    for (int k = 0; k < 2; ++k) {
        Eigen::VectorXd q = fit.p;
        const double h = 1e-6 * fit.p[k];
        q[k] += h;
        J.col(k) = (two_indices(q) - two_indices(fit.p)) / h / sigma;
    }
    const Eigen::VectorXd exact = (J.transpose() * J).inverse().diagonal().cwiseSqrt();
    for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(fit.standard_error[k], exact[k], 0.1 * exact[k]) << k;
    }
}

TEST(LeastSquares, AnOptimumBeyondABoundStopsOnIt) {
    Eigen::VectorXd start(1), lower(1), upper(1);
    start << 2;
    lower << 1;
    upper << 3;
    const auto evaluate = [](const std::vector<Eigen::VectorXd>& points) {
        std::vector<Eigen::VectorXd> r;
        for (const auto& p : points) {
            r.push_back(Eigen::VectorXd::Constant(1, (p[0] - 5) * 10)); // root at 5 > upper
        }
        return r;
    };
    const LeastSquaresResult fit =
        bounded_least_squares(evaluate, start, lower, upper, 0.1, 0.02, 30);
    EXPECT_DOUBLE_EQ(fit.p[0], 3);
    EXPECT_GT(std::abs(fit.r[0]), 0.1);
}

TEST(BinghamHeap, InvertsForTheYieldStressAndMatchesTheMiniConesHeap) {
    const double rho = 2065, g = 9.81;
    // The mini cone's trapezoid (0.07 / 0.1 / 0.06 m): 0.0051 m^2; 19.3 cm at 165 Pa
    // (docs/validation.md, "A yardstick: the Bingham heap").
    EXPECT_NEAR(heap_spread_2d(0.0051, 165, rho, g), 0.193, 0.0005);
    EXPECT_NEAR(heap_yield_stress_2d(0.0051, heap_spread_2d(0.0051, 165, rho, g), rho, g), 165,
                1e-9);
    const double volume = 1e-3;
    EXPECT_NEAR(heap_yield_stress_3d(volume, heap_spread_3d(volume, 40, rho, g), rho, g), 40, 1e-9);
    // R ~ tau_B^(-1/5): 32 times the yield stress halves the radius.
    EXPECT_NEAR(heap_spread_3d(volume, 32 * 40, rho, g), heap_spread_3d(volume, 40, rho, g) / 2,
                1e-12);
}

} // namespace
} // namespace ecc::calibration
