// The implicit incompressible pressure (incompressible.md; solver/incompressible_pressure.hpp)
// on a settled column: its pressure against rho0 g (H - z), its volume, its steps against
// the weakly compressible step's; the same numbers on 1 and 2 threads; an unconverged
// solve that stops the run. Experimental: perf/incompressible/README.md says where it
// holds and where it does not.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "engine_run_support.hpp"
#include "measure/hydrostatic_pressure.hpp"
#include "solver/dummy_tank.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_test_support.hpp"

namespace ecc {
namespace {

SolverSettings implicit_water(int dimension, Real dx,
                              PressureGradient gradient = PressureGradient::symmetric) {
    SolverSettings s = test::water(dimension, dx);
    s.pressure_gradient = gradient;
    s.wall_model = WallModel::dummy;
    s.density_filter_interval = 0;
    s.material.plastic_viscosity = 2.0; // settles within the run
    s.pressure_solver = PressureSolver::implicit;
    s.viscous_form = ViscousForm::pair;
    s.implicit_viscosity = true;
    return s;
}

// The mean height of the top layer's particles: the column's volume per unit base.
template <int D>
Real top_height(const Particles& p, Real dx) {
    Real top = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        top = std::max(top, p.x[D - 1][a]);
    }
    Real sum = 0;
    int count = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.x[D - 1][a] > top - dx / 2) {
            sum += p.x[D - 1][a];
            ++count;
        }
    }
    return sum / count;
}

struct ColumnRun {
    Real largest_error;  // the largest relative error of a layer in the lower half
    Real wall_row_error; // the bottom layer's
    Real height_change;  // of the top layer, relative to the column's height
    std::uint64_t steps;
};

template <int D>
ColumnRun settle(const SolverSettings& s, Real width, int rows, Real t_end, Real window) {
    FlowSolver<D> solver(test::dummy_tank<D>(s, width, rows), s);
    const Real height = rows * s.dx;
    const Real top_before = top_height<D>(solver.fluid(), s.dx);
    const Real rho_g = 1000 * 9.81;
    std::vector<PressureLayer> layers; // averaged over the last `window` of the run
    int samples = 0;
    while (solver.time() < t_end) {
        solver.step();
        const auto problem = solver.check_stability();
        EXPECT_FALSE(problem) << "step " << solver.steps() << ": " << problem->detail;
        if (problem) {
            break;
        }
        if (solver.time() >= t_end - window) {
            // The layers from the floor up; the top one comes and goes (3D).
            const auto now = hydrostatic_layers<D>(solver.fluid(), s.dx, rho_g, 0);
            if (layers.empty()) {
                layers = now;
            } else {
                layers.resize(std::min(layers.size(), now.size()));
                for (std::size_t i = 0; i < layers.size(); ++i) {
                    layers[i].mean += now[i].mean;
                    layers[i].expected += now[i].expected;
                }
            }
            ++samples;
        }
    }
    for (PressureLayer& layer : layers) {
        layer.mean /= samples;
        layer.expected /= samples;
    }
    EXPECT_GE(layers.size(), static_cast<std::size_t>(rows - 2));
    ColumnRun run{0, 0, 0, solver.steps()};
    const Real bottom = layers.front().expected;
    run.wall_row_error = std::abs(layers.front().mean - bottom) / bottom;
    for (const PressureLayer& layer : layers) {
        if (layer.expected > 0.5 * bottom) {
            run.largest_error =
                std::max(run.largest_error, std::abs(layer.mean - layer.expected) / layer.expected);
        }
    }
    run.height_change = std::abs(top_height<D>(solver.fluid(), s.dx) - top_before) / height;
    return run;
}

// 2D, 25 rows at dx = 4 mm in a 10 cm tank, 2 s, the implicit viscous step; the layers'
// pressures averaged over the last 0.5 s (an instant's carry the settled column's noise,
// ~1-3 % and varying with dt: perf/incompressible/README.md). Measured: the lower half's
// layers within 1.1 %, the wall row 1.1 %, the top layer 0.06 % of H from where it
// started, 2,896 steps (the weakly compressible step would take ~19,000: its acoustic dt
// for a 10 cm column is 0.2 h / c0 = 105 us). With pressure_splitting = incremental:
// 0.14 %, 0.03 %, 0.33 %.
TEST(ImplicitPressure, HydrostaticColumn2D) {
    const SolverSettings s = implicit_water(2, 0.004);
    const ColumnRun run = settle<2>(s, 0.1, 25, 2.0, 0.5);
    EXPECT_LT(run.largest_error, 0.02);
    EXPECT_LT(run.wall_row_error, 0.02);
    EXPECT_LT(run.height_change, 0.005) << "the volume drifts";
    EXPECT_LT(run.steps, 3000u);
}

// 3D with the Wendland kernel (as the weakly compressible test), 12 rows at dx = 8 mm,
// 1.5 s, averaged likewise: measured 1.1 %, the wall row 0.15 %, the top 0.28 % of H, 1,430
// steps (incremental: 1.5 %, 0.8 %, 0.25 %).
TEST(ImplicitPressure, HydrostaticColumn3D) {
    SolverSettings s = implicit_water(3, 0.008);
    s.kernel = KernelType::wendland_c2;
    const ColumnRun run = settle<3>(s, 0.08, 12, 1.5, 0.5);
    EXPECT_LT(run.largest_error, 0.02);
    EXPECT_LT(run.wall_row_error, 0.02);
    EXPECT_LT(run.height_change, 0.005) << "the volume drifts";
}

// A disturbed column: the same numbers, bit for bit, on 1 and 2 threads.
void expect_same_result_on_one_and_two_threads(PressureGradient gradient) {
    auto run = [gradient](int threads) {
        tbb::global_control control(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
        const SolverSettings s = implicit_water(2, 0.004, gradient);
        FlowScene<2> scene = test::dummy_tank<2>(s, 0.1, 25);
        for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
            scene.fluid.v[0][a] = 0.02 * std::sin(37.0 * static_cast<Real>(a));
        }
        FlowSolver<2> solver(std::move(scene), s);
        for (int k = 0; k < 60; ++k) {
            solver.step();
        }
        std::vector<Real> state;
        const Particles& p = solver.fluid();
        for (std::size_t a = 0; a < p.size(); ++a) {
            state.insert(state.end(), {p.x[0][a], p.x[1][a], p.v[0][a], p.v[1][a], p.p[a]});
        }
        state.push_back(solver.time());
        return state;
    };
    const std::vector<Real> one = run(1), two = run(2);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(one[i], two[i]) << "value " << i;
    }
}

TEST(ImplicitPressure, SameResultOnOneAndTwoThreads) {
    expect_same_result_on_one_and_two_threads(PressureGradient::symmetric);
}

// A block of a very viscous liquid (mu = 17,000 Pa s, the Cross fluid's mu_0 near rest),
// 4 cm wide and high, against the tank's left wall, its right side free: it slumps at
// ~rho g H^2 / mu ~ 1 mm/s. Returns the mean outward speed of its free side (the particles
// within dx of it) at t = 0.2 s, the step held at dt.
Real viscous_block_outward_speed(bool incremental, Real dt,
                                 PressureGradient gradient = PressureGradient::symmetric) {
    const Real dx = 0.004;
    SolverSettings s = implicit_water(2, dx, gradient);
    s.material.plastic_viscosity = 17000;
    s.incremental_pressure = incremental;
    s.acceleration_cfl = 1;
    s.dt_max = dt;
    FlowSolver<2> solver(test::dummy_tank<2>(s, 0.2, 10, 0.04), s);
    while (solver.time() < 0.2 - dt / 2) {
        solver.step();
        const auto problem = solver.check_stability();
        EXPECT_FALSE(problem) << "step " << solver.steps() << ": " << problem->detail;
        if (problem) {
            break;
        }
    }
    const Particles& p = solver.fluid();
    const Real side = *std::max_element(p.x[0].begin(), p.x[0].end());
    Real sum = 0;
    int count = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.x[0][a] > side - dx) {
            sum += p.v[0][a];
            ++count;
        }
    }
    return sum / count;
}

// The pressure splitting (pressure_splitting). With the plain one each step's pressure
// pushes the free side out after the viscous solve, undamped, so the block creeps faster
// the longer the step; with the incremental one the viscous solve sees that push, and a
// steady creep satisfies the discrete Stokes balance at any dt. Measured, the side's speed
// at dt = 0.25 / 2 ms: incremental 97 / 94 um/s, plain 105 / 320 um/s.
TEST(ImplicitPressure, IncrementalSplittingKeepsAViscousCreepIndependentOfTheStep) {
    const Real fine = viscous_block_outward_speed(true, 0.25e-3);
    const Real coarse = viscous_block_outward_speed(true, 2e-3);
    const Real plain_coarse = viscous_block_outward_speed(false, 2e-3);
    EXPECT_GT(fine, 0) << "the block slumps";
    EXPECT_NEAR(coarse, fine, 0.1 * fine);
    EXPECT_GT(plain_coarse, 2 * coarse) << "the test no longer tells the splittings apart";
}

// The height, 50 ms later, of a floor-row particle of a 10-row column pushed to 0.3 dx
// behind the floor's face.
Real height_after_a_push_behind_the_floor(const SolverSettings& s) {
    const Real dx = s.dx;
    FlowScene<2> scene = test::dummy_tank<2>(s, 0.1, 10);
    std::size_t pushed = 0;
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        const Real x = scene.fluid.x[0][a], z = scene.fluid.x[1][a];
        if (z < dx && std::abs(x - 0.05) < std::abs(scene.fluid.x[0][pushed] - 0.05)) {
            pushed = a;
        }
    }
    EXPECT_NEAR(scene.fluid.x[1][pushed], dx / 2, 1e-12);
    scene.fluid.x[1][pushed] = -0.3 * dx;
    const auto id = scene.fluid.id[pushed];
    FlowSolver<2> solver(std::move(scene), s);
    while (solver.time() < 0.05) {
        solver.step();
        const auto problem = solver.check_stability();
        EXPECT_FALSE(problem) << problem->detail;
        if (problem) {
            return -dx;
        }
    }
    const Particles& p = solver.fluid();
    const auto at = std::find(p.id.begin(), p.id.end(), id) - p.id.begin();
    return p.x[1][at];
}

// A particle pushed behind the floor's face, 0.3 dx (the lattice's rows stand dx / 2 in
// front of it; at dx / 2 behind it the particle would lose the dummies), is back in front
// of it within 0.05 s: the dummies press it as a flat wall would
// (incompressible_pressure.hpp, WallCompression). Were they only to complete its support,
// it would be pushed out by the pressure's gradient alone, and in a U-box bar, between a
// ring's dummies, it stayed (perf/incompressible/README.md). Measured 50 ms later: 0.31 dx
// in front of the face (capped at the support: still 0.07 dx behind it).
TEST(ImplicitPressure, AParticlePushedBehindTheFloorsFaceComesBackOut) {
    const Real dx = 0.004;
    EXPECT_GT(height_after_a_push_behind_the_floor(implicit_water(2, dx)), 0.25 * dx);
}

// A solve held to one iteration below an unreachable tolerance fails, and at
// pressure_max_failures the stability check stops the run (the run loop: exit 3).
TEST(ImplicitPressure, UnconvergedSolvesStopTheRun) {
    SolverSettings s = implicit_water(2, 0.004);
    s.pressure_tolerance = 1e-7;
    s.pressure_max_iterations = 1;
    s.pressure_max_failures = 2;
    FlowSolver<2> solver(test::dummy_tank<2>(s, 0.1, 25), s);
    solver.step();
    EXPECT_EQ(solver.pressure_solve_statistics().failures, 1u);
    EXPECT_FALSE(solver.check_stability());
    solver.step();
    const auto problem = solver.check_stability();
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->reason, "implicit pressure solve failed");
}

// The corrected gradient (pressure_gradient = corrected; incompressible_pressure.hpp).
constexpr auto corrected = PressureGradient::corrected;

// The bounds for a settled column: the layers within 2 % of rho0 g (H - z), the
// volume within 0.5 %.
void expect_settled(const ColumnRun& run) {
    EXPECT_LT(run.largest_error, 0.02);
    EXPECT_LT(run.wall_row_error, 0.02);
    EXPECT_LT(run.height_change, 0.005) << "the volume drifts";
}

// The settled columns as above, with the incremental splitting the workability cases use.
// Measured: 2D the lower half's layers within 0.5 %, the wall row 0.5 %, the top 0.2 % of
// H; 3D 1.6 %, 1.0 %, 0.1 %.
TEST(CorrectedPressureGradient, HydrostaticColumn2D) {
    SolverSettings s = implicit_water(2, 0.004, corrected);
    s.incremental_pressure = true;
    expect_settled(settle<2>(s, 0.1, 25, 2.0, 0.5));
}

TEST(CorrectedPressureGradient, HydrostaticColumn3D) {
    SolverSettings s = implicit_water(3, 0.008, corrected);
    s.kernel = KernelType::wendland_c2;
    s.incremental_pressure = true;
    expect_settled(settle<3>(s, 0.08, 12, 1.5, 0.5));
}

// The 2D column held at dt = 8.5 ms, 1.6 h / sqrt(g H): the symmetric gradient goes
// unstable within 0.1 s (its bound is ~0.93 h / sqrt(g H): perf/incompressible/README.md),
// the corrected one settles. Measured: its layers within 0.3 %, the top 0.4 % of H, 236
// steps.
TEST(CorrectedPressureGradient, HoldsAColumnPastTheSymmetricGradientsBound) {
    auto settings = [](PressureGradient gradient) {
        SolverSettings s = implicit_water(2, 0.004, gradient);
        s.incremental_pressure = true;
        s.acceleration_cfl = 1;
        s.velocity_cfl = 1;
        s.dt_max = 0.0085;
        return s;
    };
    {
        const SolverSettings s = settings(PressureGradient::symmetric);
        FlowSolver<2> solver(test::dummy_tank<2>(s, 0.1, 25), s);
        while (solver.time() < 0.5 && !solver.check_stability().has_value()) {
            solver.step();
        }
        EXPECT_TRUE(solver.check_stability().has_value())
            << "the test no longer tells the gradients apart";
    }
    const ColumnRun run = settle<2>(settings(corrected), 0.1, 25, 2.0, 0.5);
    expect_settled(run);
    EXPECT_LT(run.steps, 240u);
}

// The viscous block's creep (above), incremental. Measured at dt = 0.25 / 2 ms: 98 / 91
// um/s (the symmetric gradient: 98 / 92). Without the symmetric term at the surface: 95 /
// 112.
TEST(CorrectedPressureGradient, AViscousCreepDoesNotDependOnTheStep) {
    const Real fine = viscous_block_outward_speed(true, 0.25e-3, corrected);
    const Real coarse = viscous_block_outward_speed(true, 2e-3, corrected);
    EXPECT_GT(fine, 0) << "the block slumps";
    EXPECT_NEAR(coarse, fine, 0.1 * fine);
}

// The particle pushed behind the floor's face (above) comes back out: the push-out.
// Measured 50 ms later: 0.59 dx in front of the face (without the push-out or the
// surface's term: 0.13 dx).
TEST(CorrectedPressureGradient, AParticlePushedBehindTheFloorsFaceComesBackOut) {
    const Real dx = 0.004;
    EXPECT_GT(height_after_a_push_behind_the_floor(implicit_water(2, dx, corrected)), 0.25 * dx);
}

TEST(CorrectedPressureGradient, SameResultOnOneAndTwoThreads) {
    expect_same_result_on_one_and_two_threads(corrected);
}

} // namespace
} // namespace ecc
