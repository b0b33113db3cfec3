// Dummy-particle walls (walls.md section 1) and density diffusion (section 3) on small
// scenes: a settled column's pressure, the dummies' extrapolated pressure, the channel
// flows' profiles against their exact ones, and what the diffusion term conserves.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "boundary/dummy_sampling.hpp"
#include "engine_run_support.hpp"
#include "measure/flow_stop.hpp"
#include "measure/hydrostatic_pressure.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/dummy_tank.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_test_support.hpp"

namespace ecc {
namespace {

using test::water;

SolverSettings dummy_water(int dimension, Real dx) {
    SolverSettings s = water(dimension, dx);
    s.wall_model = WallModel::dummy;
    s.density_diffusion = DensityDiffusion::fourtakas;
    s.density_filter_interval = 0;
    s.material.plastic_viscosity = 2.0; // settles within the run
    return s;
}

template <int D>
void expect_inside_the_tank(const Particles& p, Real width) {
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            ASSERT_GT(p.x[d][a], 0) << "particle " << a << " through a wall";
            if (d < D - 1) {
                ASSERT_LT(p.x[d][a], width) << "particle " << a << " through a wall";
            }
        }
    }
}

// The settled column's layer-mean pressure against rho0 g (H - z), H the measured surface
// (top particles + dx/2). The pressure sits below it by an offset of 0.3-0.6 rho0 g dx over
// the whole depth (measured at dx = 4, 2.5 and 2 mm in 2D, 10 and 5 mm in 3D, tank widths
// 0.05-0.2 m: the same in units of rho0 g dx, so it vanishes with dx), which near the free
// surface is a large part of a small pressure. So: every layer within 0.7 rho0 g dx; the
// wall row (the bottom layer) within 2 %; every layer in the lower half of the column
// within 3 % (measured 0.3-2.2 % in 2D).
template <int D>
void expect_hydrostatic(const FlowSolver<D>& solver) {
    const Real dx = solver.settings().dx, rho_g = 1000 * 9.81;
    const auto layers = hydrostatic_layers<D>(solver.fluid(), dx, rho_g, 0);
    ASSERT_GE(layers.size(), 14u); // the 2D column has 40 rows, the 3D one 16
    const Real bottom = layers.front().expected;
    EXPECT_NEAR(layers.front().mean, bottom, 0.02 * bottom) << "the wall row";
    for (const PressureLayer& layer : layers) {
        EXPECT_NEAR(layer.mean, layer.expected, 0.7 * rho_g * dx) << "z = " << layer.z;
        if (layer.expected > 0.5 * bottom) {
            EXPECT_NEAR(layer.mean, layer.expected, 0.03 * layer.expected) << "z = " << layer.z;
        }
    }
}

// 2D, 40 rows at dx = 2.5 mm: measured 1.0-2.0 % below the top 10 rows, the wall row 0.8 %.
TEST(DummyWalls, HydrostaticColumn2D) {
    const SolverSettings s = dummy_water(2, 0.0025);
    const Real width = 0.05;
    FlowSolver<2> solver(test::dummy_tank<2>(s, width, 40), s);
    while (solver.time() < 1.0) {
        solver.step();
        ASSERT_FALSE(solver.check_stability()) << "step " << solver.steps();
    }
    expect_inside_the_tank<2>(solver.fluid(), width);
    expect_hydrostatic(solver);
    EXPECT_LT(largest_speed<2>(solver.fluid()), 1e-3 * std::sqrt(9.81 * 0.1));
}

// 3D with the Wendland kernel (the cubic spline's 3D lattice rearranges and keeps moving at
// ~1 % of sqrt(g H): hydrostatic-3d, perf/validation/dummy-walls), 16 rows at dx = 5 mm.
TEST(DummyWalls, HydrostaticColumn3D) {
    SolverSettings s = dummy_water(3, 0.005);
    s.kernel = KernelType::wendland_c2;
    const Real width = 0.04;
    FlowSolver<3> solver(test::dummy_tank<3>(s, width, 16), s);
    while (solver.time() < 1.5) {
        solver.step();
        ASSERT_FALSE(solver.check_stability()) << "step " << solver.steps();
    }
    expect_inside_the_tank<3>(solver.fluid(), width);
    expect_hydrostatic(solver);
    EXPECT_LT(largest_speed<3>(solver.fluid()), 1e-3 * std::sqrt(9.81 * 0.08));
}

// Adami's extrapolation at the start (hydrostatic density, at rest): a floor dummy at depth
// z_w < 0 carries rho0 g (H - z_w), more than the fluid above it; the expected value is the
// kernel mean of the fluid's pressure plus the hydrostatic step rho g (z_f - z_w), exact
// for a linear field away from the walls' corners.
TEST(DummyWalls, FloorDummiesCarryTheHydrostaticPressureBelowTheFluid) {
    SolverSettings s = dummy_water(2, 0.0025);
    const Real width = 0.05, height = 40 * s.dx;
    FlowSolver<2> solver(test::dummy_tank<2>(s, width, 40), s);
    solver.evaluate();
    const BoundaryParticles& walls = solver.scene().walls;
    const AlignedVector<Real>& p = solver.dummy_walls().pressure();
    int checked = 0;
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const Real x = walls.x[0][k], z = walls.x[1][k];
        // The dummies with fluid within their support (the third row, 2.5 dx deep, has
        // none at h = 1.3 dx: p_w = 0 there, and no fluid particle reaches it).
        if (z < 0 && z > -(2 * s.h - 0.5 * s.dx) && x > 0.3 * width && x < 0.7 * width) {
            const Real expected = 1000 * 9.81 * (height - z);
            EXPECT_NEAR(p[k], expected, 0.005 * expected) << "x = " << x << ", z = " << z;
            ++checked;
        }
    }
    EXPECT_GE(checked, 12);
}

// Density diffusion (molteni) on a density bump at rest: its pair term times V_a is
// antisymmetric in a and b (V_a V_b (rho_a - rho_b) F_ab), so sum_a V_a (d rho_a/dt) of the
// diffusion is 0 to round-off: with equal masses, sum_a m ln rho_a, the mass's measure,
// does not change through it; and it shrinks the bump: sum_a V_a (rho_a - rho0) (d rho_a/dt)
// < 0.
TEST(DensityDiffusion, ConservesAndShrinksAPerturbation) {
    auto rates = [](DensityDiffusion diffusion) {
        SolverSettings s = dummy_water(2, 0.0025);
        s.density_diffusion = diffusion;
        s.correction = KernelCorrection::none;
        FlowScene<2> scene = test::dummy_tank<2>(s, 0.05, 20);
        scene.body_force = {0, 0};
        for (std::size_t a = 0; a < scene.fluid.size(); ++a) { // uniform, then a bump
            scene.fluid.rho[a] = 1000 * (1 + 0.01 * std::sin(60.0 * scene.fluid.x[0][a]) *
                                                 std::cos(90.0 * scene.fluid.x[1][a]));
        }
        FlowSolver<2> solver(std::move(scene), s);
        solver.evaluate();
        const Particles& p = solver.fluid();
        std::vector<Real> volume_rate(p.size()), deviation(p.size());
        for (std::size_t a = 0; a < p.size(); ++a) {
            volume_rate[a] = p.mass[a] / p.rho[a] * solver.fields().drho[a];
            deviation[a] = p.rho[a] - 1000;
        }
        return std::pair{volume_rate, deviation};
    };
    const auto [with, deviation] = rates(DensityDiffusion::molteni);
    const auto [without, unused] = rates(DensityDiffusion::none);
    Real sum = 0, scale = 0, shrink = 0;
    for (std::size_t a = 0; a < with.size(); ++a) {
        const Real diffusion = with[a] - without[a];
        sum += diffusion;
        scale += std::abs(diffusion);
        shrink += diffusion * deviation[a];
    }
    ASSERT_GT(scale, 0);
    EXPECT_LT(std::abs(sum), 1e-10 * scale);
    EXPECT_LT(shrink, 0);
}

// A column at its hydrostatic density: Fourtakas' term is Molteni's with the hydrostatic
// part of the density difference taken out. In the interior both vanish (the Laplacian of
// a linear field); at the floor and the free surface, where the neighbours are one-sided,
// Molteni's pulls the column toward uniform density and Fourtakas' nearly not. Nearly:
// rho^H_ab takes the Tait law's slope at the surface, (rho0 / 7) rho0 |g| / B, where the
// column's is (1 + rho0 |g| depth / B)^(-6/7) of it, so at depth d a residual of
// 1 - (1 + k d)^(-6/7) <= (6/7) k H of Molteni's remains, k = rho0 |g| / B: 0.06 for
// coef_c = 10, whatever H (measured 0.059 at the floor).
TEST(DensityDiffusion, FourtakasLeavesTheHydrostaticColumnAlone) {
    auto diffusion_rate = [](DensityDiffusion diffusion) {
        SolverSettings s = dummy_water(2, 0.0025);
        s.density_diffusion = diffusion;
        FlowSolver<2> solver(test::dummy_tank<2>(s, 0.05, 40), s);
        solver.evaluate();
        const Particles& p = solver.fluid();
        std::vector<std::pair<Real, Real>> rate; // (position key, d rho/dt)
        for (std::size_t a = 0; a < p.size(); ++a) {
            rate.push_back({p.x[0][a] * 1e3 + p.x[1][a], solver.fields().drho[a]});
        }
        std::sort(rate.begin(), rate.end());
        return rate;
    };
    const auto none = diffusion_rate(DensityDiffusion::none);
    const auto molteni = diffusion_rate(DensityDiffusion::molteni);
    const auto fourtakas = diffusion_rate(DensityDiffusion::fourtakas);
    ASSERT_EQ(none.size(), molteni.size());
    Real largest_molteni = 0, largest_fourtakas = 0;
    for (std::size_t a = 0; a < none.size(); ++a) {
        largest_molteni = std::max(largest_molteni, std::abs(molteni[a].second - none[a].second));
        largest_fourtakas =
            std::max(largest_fourtakas, std::abs(fourtakas[a].second - none[a].second));
    }
    ASSERT_GT(largest_molteni, 0);
    const Real k_h = 7 * 9.81 / (10 * 10 * 9.81); // k H = 7 |g| H / c0^2, c0 = 10 sqrt(g H)
    EXPECT_LT(largest_fourtakas, 1.05 * (6.0 / 7.0) * k_h * largest_molteni)
        << largest_fourtakas << " against " << largest_molteni;
}

// Poiseuille flow between dummy plates (H = 20 and 40 dx, the pair viscous form): within
// 2 % (L2) of the no-slip parabola, and the wall's slip smaller at the finer spacing.
// Measured at H = 20 / 40 / 80 dx: L2 0.33 / 0.40 / 0.57 %, slip 0.55 / 0.07 / 0.04 % of
// u_max. What remains is the bulk's (the curvature 0.5-0.6 % off g_x / (2 nu) at every
// spacing), not the wall's. The implicit viscous step, with the dummies in its system,
// meets the same 2 %.
TEST(DummyWalls, PoiseuilleProfileIsTheNoSlipParabola) {
    const test::TempDir dir;
    const std::string base = "--case poiseuille-2d --set wall_model=dummy --set viscous_form=pair";
    const auto coarse = test::run_case_summary(dir, base, "coarse")["indices"];
    const auto fine = test::run_case_summary(dir, base + " --set dx=0.0005", "fine")["indices"];
    const auto implicit = test::run_case_summary(dir, base + " --set viscosity_solver=implicit",
                                                 "implicit")["indices"];
    EXPECT_LT(coarse["profile_error_l2"].get<double>(), 0.02);
    EXPECT_LT(fine["profile_error_l2"].get<double>(), 0.02);
    EXPECT_LT(implicit["profile_error_l2"].get<double>(), 0.02);
    EXPECT_LT(std::abs(fine["wall_slip_m_s"].get<double>()),
              std::abs(coarse["wall_slip_m_s"].get<double>()));
}

// Couette flow between dummy plates: the whole profile within 1 % (L2) of the linear one.
TEST(DummyWalls, CouetteProfileIsLinear) {
    const test::TempDir dir;
    const auto summary = test::run_case_summary(
        dir, "--case couette-2d --set wall_model=dummy --set viscous_form=pair");
    ASSERT_EQ(summary["status"], "ok");
    EXPECT_LT(summary["indices"]["profile_error_l2"].get<double>(), 0.01);
    EXPECT_LT(summary["indices"]["shear_rate_error"].get<double>(), 0.01);
}

} // namespace
} // namespace ecc
