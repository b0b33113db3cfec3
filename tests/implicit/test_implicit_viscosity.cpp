// The implicit viscous step in the solver (flow_solver.cpp, step()): against the explicit
// pair form and the analytic decay of a shear wave, far beyond the explicit viscous time
// step limit, bit for bit on 1 and 2 threads, the stop after failed solves, and the keys.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "config/config.hpp"
#include "core/error.hpp"
#include "implicit_test_support.hpp"

namespace ecc {
namespace {

struct Decay {
    Real rate; // -ln(A(t)/A(0)) / t, 1/s
    Real dt;   // the last step's dt
    std::uint64_t steps;
};

// Runs the shear wave (ny particles over one wavelength, 10 along x) to t_end and fits
// the mode's decay rate.
Decay run_shear_wave(Real mu, bool implicit, int ny, Real t_end) {
    const SolverSettings s = test::pair_form_liquid(0.001, mu, implicit);
    FlowSolver<2> solver(test::shear_wave(s, 10, ny, 1e-3), s);
    const Real k = 2 * std::numbers::pi / (ny * s.dx);
    const Real start = test::shear_wave_amplitude(solver.fluid(), k);
    while (solver.time() < t_end) {
        solver.step();
    }
    EXPECT_FALSE(solver.check_stability());
    const Real end = test::shear_wave_amplitude(solver.fluid(), k);
    return {-std::log(end / start) / solver.time(), solver.dt(), solver.steps()};
}

Real analytic_rate(Real mu, int ny) {
    const Real k = 2 * std::numbers::pi / (ny * 0.001);
    return mu / 1000 * k * k;
}

// mu = 1 Pa s: the viscous limit (1e-4 s) is above the acoustic one (~4e-5 s), so both run
// at the same acoustic dt and the explicit pair form is stable: like with like.
TEST(ImplicitViscosity, AgreesWithTheExplicitPairFormAndTheAnalyticDecay) {
    const Real mu = 1;
    const int ny = 30; // k dx = 0.21
    const Real t_end = 0.01;
    const Decay explicit_run = run_shear_wave(mu, false, ny, t_end);
    const Decay implicit_run = run_shear_wave(mu, true, ny, t_end);
    const Real analytic = analytic_rate(mu, ny);
    EXPECT_NEAR(implicit_run.dt, explicit_run.dt, 1e-3 * explicit_run.dt);
    // Backward Euler's error in the rate is nu k^2 dt / 2 relative (1e-3 here; measured
    // 0.09 %).
    const Real time_error = analytic * implicit_run.dt / 2;
    EXPECT_NEAR(implicit_run.rate / explicit_run.rate, 1, 2 * time_error);
    // The SPH Laplacian on a lattice at k dx = 0.21, h/dx = 1.3 misses nabla^2 by
    // O((k h)^2 / 12) = 0.6 % (measured: 0.6 % explicit, 0.7 % implicit); allow 2 %.
    EXPECT_NEAR(explicit_run.rate / analytic, 1, 0.02);
    EXPECT_NEAR(implicit_run.rate / analytic, 1, 0.02);
}

// mu chosen so that the acoustic dt, which the implicit run takes, is 100 times the
// explicit viscous limit 0.1 rho dx^2 / mu; the explicit reference runs at that limit.
TEST(ImplicitViscosity, StableAndAccurateAtAHundredTimesTheViscousLimit) {
    const SolverSettings s = test::pair_form_liquid(0.001, 1, true);
    const Real c0 = s.coef_c * std::sqrt(s.gravity * 0.04);
    const Real acoustic = s.cfl * s.h / c0;
    const Real mu = 100 * 0.1 * 1000 * s.dx * s.dx / acoustic;
    const int ny = 100; // k dx = 0.063
    const Real analytic = analytic_rate(mu, ny);
    const Real t_end = 1 / analytic; // one e-folding
    const Decay implicit_run = run_shear_wave(mu, true, ny, t_end);
    const Decay explicit_run = run_shear_wave(mu, false, ny, t_end);
    const Real viscous_limit = 0.1 * 1000 * s.dx * s.dx / mu;
    EXPECT_GE(implicit_run.dt, 99 * viscous_limit);
    EXPECT_LE(explicit_run.dt, viscous_limit * (1 + 1e-9));
    // Backward Euler's rate is ln(1 + nu k^2 dt)/dt = nu k^2 (1 - nu k^2 dt / 2 + ...):
    // 1.97 % low here (measured 1.92 %); allow twice the leading term.
    const Real time_error = analytic * implicit_run.dt / 2;
    EXPECT_GT(time_error, 0.01); // the test is in the regime where dt matters
    EXPECT_NEAR(implicit_run.rate / explicit_run.rate, 1, 2 * time_error);
    EXPECT_LT(implicit_run.rate, explicit_run.rate); // backward Euler under-damps the rate
    EXPECT_NEAR(explicit_run.rate / analytic, 1, 0.01);
    EXPECT_LT(implicit_run.steps * 50, explicit_run.steps);
}

template <class F>
auto with_threads(int threads, F&& f) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(threads));
    return f();
}

// The Cross material in a tank (some 6000 particles: several CG blocks and many cell
// blocks), 20 steps at the acoustic dt.
TEST(ImplicitViscosity, SameResultOnOneAndTwoThreads) {
    auto run = [] {
        SolverSettings s = test::pair_form_liquid(0.001, 17, true);
        s.rheology = RheologyModel::cross;
        s.material = RheologyParameters{};
        s.wall_viscosity = 0.55;
        s.artificial_viscosity = 0.5;
        s.xsph_epsilon = 0.5;
        s.density_filter_interval = 10;
        s.cg_tolerance = 1e-6;
        FlowSolver<2> solver(test::disturbed_tank<2>(s, 0.1, 0.06, 0.0), s);
        for (int k = 0; k < 20; ++k) {
            solver.step();
        }
        EXPECT_FALSE(solver.check_stability());
        EXPECT_EQ(solver.viscous_solve_statistics().failures, 0u);
        std::vector<Real> state;
        const Particles& p = solver.fluid();
        for (std::size_t a = 0; a < p.size(); ++a) {
            state.insert(state.end(), {p.x[0][a], p.x[1][a], p.v[0][a], p.v[1][a], p.rho[a]});
        }
        state.push_back(solver.time());
        state.push_back(static_cast<Real>(solver.viscous_solve_statistics().iterations));
        return state;
    };
    const auto one = with_threads(1, run);
    const auto two = with_threads(2, run);
    ASSERT_EQ(one.size(), two.size());
    ASSERT_GT(one.size(), 5 * 5000u);
    for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(one[i], two[i]) << "value " << i;
    }
}

TEST(ImplicitViscosity, StopsAfterCgMaxFailuresUnconvergedSolves) {
    SolverSettings s = test::pair_form_liquid(0.002, 17, true);
    s.rheology = RheologyModel::cross;
    s.material = RheologyParameters{};
    s.cg_tolerance = 1e-14;
    s.cg_max_iterations = 1;
    s.cg_max_failures = 3;
    FlowSolver<2> solver(test::disturbed_tank<2>(s, 0.04, 0.03, 0.0), s);
    solver.step(); // two failed solves
    EXPECT_EQ(solver.viscous_solve_statistics().failures, 2u);
    EXPECT_FALSE(solver.check_stability());
    solver.step();
    const auto problem = solver.check_stability();
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->reason, "implicit viscous solve failed");
    EXPECT_EQ(solver.viscous_solve_statistics().step_iterations, 2);
    EXPECT_GT(solver.viscous_solve_statistics().step_relative_residual, 1e-14);
}

TEST(ImplicitViscosity, KeysAndTheStressDivergenceRejection) {
    ParameterSchema schema;
    add_solver_parameters(schema, default_solver_settings(2));
    Config config("test", schema);
    EXPECT_FALSE(read_solver_settings(config, 2).implicit_viscosity);
    EXPECT_EQ(read_solver_settings(config, 2).viscous_form, ViscousForm::stress_divergence);
    config.apply_assignment("viscosity_solver=implicit");
    EXPECT_THROW(read_solver_settings(config, 2), InputError);
    config.apply_assignment("viscous_form=pair");
    config.apply_assignment("cg_tolerance=1e-8");
    config.apply_assignment("cg_max_iterations=50");
    config.apply_assignment("cg_max_failures=2");
    const SolverSettings s = read_solver_settings(config, 2);
    EXPECT_TRUE(s.implicit_viscosity);
    EXPECT_EQ(s.viscous_form, ViscousForm::pair);
    EXPECT_EQ(s.cg_tolerance, 1e-8);
    EXPECT_EQ(s.cg_max_iterations, 50);
    EXPECT_EQ(s.cg_max_failures, 2);
}

} // namespace
} // namespace ecc
