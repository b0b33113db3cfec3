// The WCSPH solver on small scenes: conservation, thread-count independence, the
// hydrostatic pressure of a settled column, and the stability checks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_sampling.hpp"
#include "partition_dummies_support.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_test_support.hpp"
#include "solver/stability_check.hpp"

namespace ecc {
namespace {

using test::water;

// A block of fluid in the middle of an empty domain, with random velocities.
FlowScene<2> free_blob(const SolverSettings& s) {
    FlowScene<2> scene;
    scene.fill_height = 0.05;
    scene.lower = {-0.1, -0.1};
    scene.upper = {0.15, 0.15};
    const auto eos = TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, 9.81,
                                                           scene.fill_height);
    add_lattice_fill<2>(scene.fluid, {0.0, 0.0}, {0.05, 0.05}, s.dx, 0.05, eos, 0.0);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<Real> speed(-0.05, 0.05);
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        scene.fluid.v[0][a] = speed(random);
        scene.fluid.v[1][a] = speed(random);
    }
    scene.body_force = {0, 0};
    return scene;
}

TEST(FlowSolver, ConservesMassAndLinearMomentumWithoutKernelCorrection) {
    SolverSettings s = water(2, 0.0025);
    s.correction = KernelCorrection::none;
    FlowSolver<2> solver(free_blob(s), s);
    auto totals = [&] {
        const Particles& p = solver.fluid();
        Real mass = 0, px = 0, py = 0, scale = 0;
        for (std::size_t a = 0; a < p.size(); ++a) {
            mass += p.mass[a];
            px += p.mass[a] * p.v[0][a];
            py += p.mass[a] * p.v[1][a];
            scale += p.mass[a] * std::hypot(p.v[0][a], p.v[1][a]);
        }
        return std::array<Real, 4>{mass, px, py, scale};
    };
    const auto before = totals();
    for (int k = 0; k < 100; ++k) {
        solver.step();
    }
    ASSERT_FALSE(solver.check_stability());
    const auto after = totals();
    // Mass: particle masses never change (re-sorting only permutes them); the sums differ
    // only by summation order.
    EXPECT_NEAR(after[0], before[0], 1e-14 * before[0]);
    // Momentum: every pair term is antisymmetric without correction (model.md section 3),
    // so only round-off changes the total: 1e-6 of the momentum scale sum m |v|.
    EXPECT_NEAR(after[1], before[1], 1e-6 * before[3]);
    EXPECT_NEAR(after[2], before[2], 1e-6 * before[3]);
}

// Every particle's position, velocity and density, and the time.
template <int D>
std::vector<Real> state_of(const FlowSolver<D>& solver) {
    std::vector<Real> state;
    const Particles& p = solver.fluid();
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            state.push_back(p.x[d][a]);
            state.push_back(p.v[d][a]);
        }
        state.push_back(p.rho[a]);
    }
    state.push_back(solver.time());
    return state;
}

void expect_same(const std::vector<Real>& one, const std::vector<Real>& two) {
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_EQ(one[i], two[i]) << "value " << i;
    }
}

template <class F>
std::vector<Real> run_with_threads(int threads, F&& make_solver_and_run) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(threads));
    return make_solver_and_run();
}

// A 3D column in a tank: the same numbers, bit for bit, on 1 and 2 threads.
TEST(FlowSolver, SameResultOnOneAndTwoThreads3D) {
    auto run = [] {
        SolverSettings s = water(3, 0.01);
        FlowScene<3> scene;
        scene.fill_height = 0.05;
        scene.lower = {-0.05, -0.05, -0.05};
        scene.upper = {0.15, 0.15, 0.15};
        const auto eos = TaitEquationOfState::from_fill_height(1000, s.coef_c, 9.81, 0.05);
        add_lattice_fill<3>(scene.fluid, {0.005, 0.005, 0.005}, {0.075, 0.075, 0.045}, s.dx, 0.045,
                            eos, 9.81);
        scene.walls.add(sample_open_box_3d({0, 0, 0}, {0.1, 0.1, 0.1}, s.dx), 0);
        scene.parts.push_back({"tank", MotionSchedule::stationary()});
        scene.body_force = {0, 0, -9.81};
        // Start from a disturbed state so that every term is exercised.
        for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
            scene.fluid.v[0][a] = 0.05 * std::sin(37.0 * a);
        }
        FlowSolver<3> solver(std::move(scene), s);
        for (int k = 0; k < 200; ++k) {
            solver.step();
        }
        return state_of(solver);
    };
    expect_same(run_with_threads(1, run), run_with_threads(2, run));
}

// The dummy walls' extrapolation and pair terms, density diffusion and the implicit viscous
// step with the dummies in its system, without and with the interface law: the same
// numbers, bit for bit, on 1 and 2 threads.
TEST(FlowSolver, SameResultOnOneAndTwoThreadsWithDummyWalls) {
    for (const WallSlip slip : {WallSlip::none, WallSlip::interface}) {
        auto run = [slip] {
            SolverSettings s = water(2, 0.005);
            s.wall_slip = slip;
            s.wall_yield_stress = 1;
            s.wall_slip_coefficient = 50;
            s.wall_model = WallModel::dummy;
            s.density_diffusion = DensityDiffusion::fourtakas;
            s.density_filter_interval = 0;
            s.viscous_form = ViscousForm::pair;
            s.implicit_viscosity = true;
            s.material.plastic_viscosity = 0.5;
            FlowScene<2> scene;
            scene.fill_height = 0.1;
            scene.lower = {-0.05, -0.05};
            scene.upper = {0.25, 0.2};
            const auto eos = TaitEquationOfState::from_fill_height(1000, s.coef_c, 9.81, 0.1);
            add_lattice_fill<2>(scene.fluid, {0, 0}, {0.1, 0.1}, s.dx, 0.1, eos, 9.81);
            scene.walls.add(dummy_open_box(2, {0, 0, 0}, {0.2, 0.15, 0}, s.dx, 3), 0);
            scene.parts.push_back({"tank", MotionSchedule::stationary()});
            scene.body_force = {0, -9.81};
            FlowSolver<2> solver(std::move(scene), s);
            for (int k = 0; k < 200; ++k) {
                solver.step();
            }
            std::vector<Real> state = state_of(solver);
            for (const Real pw : solver.dummy_walls().pressure()) {
                state.push_back(pw);
            }
            return state;
        };
        expect_same(run_with_threads(1, run), run_with_threads(2, run));
    }
}

// The last steps land on t_end: the last takes what is left, and the one before shares
// the rest with it when less than two steps were left, so neither is a sliver.
TEST(FlowSolver, TheLastStepsLandOnTheEndTime) {
    SolverSettings s = water(2, 0.005);
    s.t_end = 0.01;
    FlowSolver<2> solver(free_blob(s), s);
    std::vector<Real> steps;
    while (solver.time() < s.t_end * (1 - 1e-12)) { // as run/flow_run.cpp
        const Real before = solver.time();
        solver.step();
        steps.push_back(solver.time() - before);
    }
    ASSERT_GE(steps.size(), 10u);
    EXPECT_NEAR(solver.time(), s.t_end, 1e-15);
    const Real full = steps[steps.size() - 3]; // the last step the end did not shorten
    EXPECT_GE(steps.back(), 0.4 * full);
    EXPECT_GE(steps[steps.size() - 2], 0.4 * full);
    EXPECT_LE(steps.back() + steps[steps.size() - 2], 2.1 * full);
}

TEST(StabilityCheck, NamesTheFirstBadParticle) {
    const Real dx = 0.01;
    Particles p(2);
    for (int i = 0; i < 5; ++i) {
        const Real x[2] = {0.05 + i * dx, 0.05};
        p.add(Kind::mortar, x, 1000, 0.1);
    }
    BoundaryParticles walls(2);
    walls.add(sample_segment({0, 0, 0}, {0.2, 0, 0}, dx, {0, 1, 0}), 0);
    CellGrid<2> grid({-0.1, -0.1}, {0.3, 0.3}, 0.026, 0.001);
    grid.build(walls);
    StabilityLimits limits;
    limits.rho0 = 1000;
    const std::array<Real, 2> lower = {-0.1, -0.1}, upper = {0.3, 0.3};
    auto check = [&] { return check_stability<2>(p, limits, lower, upper, walls, grid); };
    EXPECT_FALSE(check());

    auto find = [&](ParticleIndex id) {
        return static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), id) - p.id.begin());
    };
    p.rho[find(3)] = 2500;
    auto problem = check();
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->reason, "density out of range");
    EXPECT_NE(problem->detail.find("mortar particle"), std::string::npos) << problem->detail;
    EXPECT_NE(problem->detail.find("(id 3)"), std::string::npos) << problem->detail;
    p.rho[find(3)] = 1000;

    p.v[1][find(1)] = std::nan("");
    problem = check();
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->reason, "non-finite state");
    p.v[1][find(1)] = 0;

    p.x[0][find(4)] = 0.5;
    problem = check();
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->reason, "particle left the domain");
    p.x[0][find(4)] = 0.09;

    p.x[1][find(2)] = -0.003; // just below the floor
    problem = check();
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->reason, "particle crossed a wall");
    EXPECT_NE(problem->detail.find("-0.003"), std::string::npos) << problem->detail;

    // Past the floor's end (x = 0.2), below its plane but beyond the last boundary
    // particle's footprint (one spacing): flowed around the end, as under a lifted cone's
    // rim, not through the wall.
    p.x[0][find(2)] = 0.215;
    EXPECT_FALSE(check());
}

// Dummy walls at a thin sheet's convex edge: the U-box partition (10 mm, x = 0.1-0.11 m,
// from its lower edge z = 0.19 m up) at dx = 4 mm, a set of layers per face. A particle 2 mm
// in front of the face beside the edge is in the fluid, although it lies in the patch of
// the bottom face's edge row (the run that stopped at t = 0.053 s had one there); a
// particle 3 mm into the sheet has crossed it.
TEST(StabilityCheck, AParticleBesideAThinSheetsEdgeHasNotCrossedIt) {
    const Real dx = 0.004;
    const auto sheet = test::partition_dummies(dx);
    BoundaryParticles walls(3);
    walls.add(sheet, 0);
    const std::array<Real, 3> lower = {-0.05, -0.05, -0.05}, upper = {0.25, 0.2, 0.45};
    CellGrid<3> grid(lower, upper, 3 * dx, 0.0005);
    grid.build(walls);
    StabilityLimits limits;
    limits.rho0 = 1000;
    limits.spacing = dx;
    auto crossed = [&](Real x, Real y, Real z) {
        Particles p(3);
        const Real position[3] = {x, y, z};
        p.add(Kind::mortar, position, 1000, 0.1);
        const auto problem = check_stability<3>(p, limits, lower, upper, walls, grid);
        return problem && problem->reason == "particle crossed a wall";
    };
    EXPECT_FALSE(crossed(0.09795, 0.117971, 0.192029)); // the stopped run's particle
    EXPECT_FALSE(crossed(0.098, 0.07, 0.1905));
    EXPECT_FALSE(crossed(0.105, 0.07, 0.1875)); // under the edge, in the gate's opening
    EXPECT_TRUE(crossed(0.103, 0.07, 0.25));    // 3 mm into the sheet
    EXPECT_TRUE(crossed(0.105, 0.07, 0.1925));  // 2.5 mm up through its lower edge
}

} // namespace
} // namespace ecc

namespace ecc {
namespace {

// A blob of water with a chain of three light fibre particles stretched 10 % along x
// inside it; the fibre material only `with_fibres` (otherwise the links are inert).
FlowScene<2> blob_with_stretched_fibre(const SolverSettings& s, bool with_fibres) {
    FlowScene<2> scene = free_blob(s);
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        scene.fluid.v[0][a] = scene.fluid.v[1][a] = 0;
    }
    FibreParameters fibre;
    fibre.particles_per_fibre = 3;
    fibre.length = 0.002;
    const Real stretched = 1.1 * fibre.rest_length();
    ParticleIndex previous = 0;
    for (int k = 0; k < 3; ++k) {
        const Real x[2] = {0.02 + k * stretched, 0.0251};
        const ParticleIndex i = scene.fluid.add(Kind::fibre, x, 1000, 1e-5, 0);
        if (k > 0) {
            scene.fluid.links.add(previous, i, fibre.rest_length());
        }
        previous = i;
    }
    if (with_fibres) {
        scene.fibres = fibre;
    }
    return scene;
}

// fibre_link_solver = explicit: the fibre links enter every evaluation: with fibres, dv
// differs from the same scene without them by exactly the link accelerations, and a light
// fibre sets the time step.
TEST(FlowSolver, ExplicitFibreLinkForcesEnterTheEvaluation) {
    SolverSettings s = water(2, 0.0025);
    s.implicit_fibre_links = false;
    auto scene_with_fibre = [&](bool with_fibres) {
        return blob_with_stretched_fibre(s, with_fibres);
    };
    FlowSolver<2> with(scene_with_fibre(true), s);
    FlowSolver<2> without(scene_with_fibre(false), s);
    with.evaluate();
    without.evaluate();
    const FibreParameters fibre = *with.scene().fibres;
    const Real tension = fibre.axial_stiffness() * 0.1; // EA (r/r0 - 1)
    const Particles& p = with.fluid();
    const Particles& q = without.fluid();
    int checked = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] != Kind::fibre) {
            continue;
        }
        // Both solvers sorted the same particles the same way.
        ASSERT_EQ(p.id[a], q.id[a]);
        const Real expected = p.id[a] == p.size() - 3   ? tension / p.mass[a]  // first: pulled +x
                              : p.id[a] == p.size() - 1 ? -tension / p.mass[a] // last: pulled -x
                                                        : 0.0;                 // middle: balanced
        const Real difference = (*with.fields().dv[0])[a] - (*without.fields().dv[0])[a];
        EXPECT_NEAR(difference, expected, 1e-9 * tension / p.mass[a]) << "id " << p.id[a];
        EXPECT_EQ((*with.fields().dv[1])[a], (*without.fields().dv[1])[a]);
        ++checked;
    }
    EXPECT_EQ(checked, 3);
    with.step();
    EXPECT_EQ(with.limited_by(), TimeStepCriterion::fibre_link);
}

// fibre_link_solver = implicit (the default): the links stay out of the evaluation and of
// the time step, and act in the step: over one step the chain's ends are pulled toward its
// middle, by less than the explicit dt T / m (backward Euler over a stiff link), and the
// step is several times the explicit fibre-link limit.
TEST(FlowSolver, ImplicitFibreLinksActInTheStepWithoutLimitingIt) {
    const SolverSettings s = water(2, 0.0025);
    ASSERT_TRUE(s.implicit_fibre_links);
    FlowSolver<2> with(blob_with_stretched_fibre(s, true), s);
    FlowSolver<2> without(blob_with_stretched_fibre(s, false), s);
    with.evaluate();
    without.evaluate();
    for (int d = 0; d < 2; ++d) {
        EXPECT_EQ(*with.fields().dv[d], *without.fields().dv[d]);
    }
    with.step();
    without.step();
    EXPECT_NE(with.limited_by(), TimeStepCriterion::fibre_link);
    const FibreParameters fibre = *with.scene().fibres;
    const Real link_limit = 0.2 * std::sqrt(1e-5 * fibre.rest_length() / fibre.axial_stiffness());
    const Real dt = with.time();
    EXPECT_GT(dt, 5 * link_limit);
    const Real tension = fibre.axial_stiffness() * 0.1;
    const Particles& p = with.fluid();
    const Particles& q = without.fluid();
    int checked = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] != Kind::fibre || p.id[a] == p.size() - 2) {
            continue;
        }
        ASSERT_EQ(p.id[a], q.id[a]);
        const Real pull = p.id[a] == p.size() - 3 ? 1 : -1; // the first toward +x
        const Real change = pull * (p.v[0][a] - q.v[0][a]);
        EXPECT_GT(change, 0) << "id " << p.id[a];
        EXPECT_LT(change, dt * tension / p.mass[a]) << "id " << p.id[a];
        ++checked;
    }
    EXPECT_EQ(checked, 2);
}

} // namespace
} // namespace ecc

namespace ecc {
namespace {

// Imposed simple shear v = (gamma y, 0) on a lattice: with the gradient correction the
// strain-rate pass is exact for a linear field, so the interior particles (support inside
// the block) get gdot = gamma and mu_eff = mu_Cross(gamma) to round-off (1e-5 relative
// leaves ample room for the ~1e-13 of the 3x3 inverse and the sums).
TEST(FlowSolver, StrainRatePassGivesTheImposedShearRate) {
    SolverSettings s = water(2, 0.002);
    s.correction = KernelCorrection::gradient;
    s.rheology = RheologyModel::cross;
    s.material = RheologyParameters{};
    const Real gamma = 3.0; // 1/s
    FlowScene<2> scene;
    scene.fill_height = 0.04;
    scene.lower = {-0.01, -0.01};
    scene.upper = {0.05, 0.05};
    const auto eos = TaitEquationOfState::from_fill_height(2065, s.coef_c, 9.81, 0.04);
    add_lattice_fill<2>(scene.fluid, {0, 0}, {0.04, 0.04}, s.dx, 0.04, eos, 0.0);
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        scene.fluid.v[0][a] = gamma * scene.fluid.x[1][a];
    }
    FlowSolver<2> solver(std::move(scene), s);
    solver.evaluate();
    const CrossRheology cross(s.material);
    const Particles& p = solver.fluid();
    int interior = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        const Real inset = 2 * s.h + 1e-9;
        if (p.x[0][a] < inset || p.x[0][a] > 0.04 - inset || p.x[1][a] < inset ||
            p.x[1][a] > 0.04 - inset) {
            continue;
        }
        ++interior;
        EXPECT_NEAR(solver.fields().shear_rate[a], gamma, 1e-5 * gamma);
        EXPECT_NEAR(solver.fields().mu_eff[a], cross.mu_eff(gamma), 1e-5 * cross.mu_eff(gamma));
        // tau_xy = mu_eff gamma; tau_xx = tau_yy = 0 (to the round-off of the gradient).
        const Real tau_xy =
            solver.force_terms().stress_over_rho2(a, stress_index<2>(0, 1)) * p.rho[a] * p.rho[a];
        EXPECT_NEAR(tau_xy, cross.mu_eff(gamma) * gamma, 1e-5 * cross.mu_eff(gamma) * gamma);
    }
    EXPECT_GT(interior, 100);
}

} // namespace
} // namespace ecc
