// Verification runs of the solver that take seconds in a Release build (minutes under the
// sanitizers, whose preset leaves the label `verification` out).
#include <cmath>

#include <gtest/gtest.h>

#include "boundary/wall_sampling.hpp"
#include "measure/hydrostatic_pressure.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_test_support.hpp"

namespace ecc {
namespace {

using test::water;

// A settled 2D column: the layer-mean pressure follows rho0 g (H - z) within 5 % below
// the top three layers (at the surface the relative error of a near-zero pressure is
// meaningless), and no particle crosses a wall. Scale-free: a 0.1 m column at dx = 4 mm
// (25 layers), a viscous liquid (mu = 2 Pa s) so it settles within 1 s.
//
// Run without kernel correction: with the Shepard correction the wall layers carry
// 6-14 % less pressure than hydrostatic (the repulsive wall, not the pressure, then holds
// the bottom layers: docs/validation.md, "Verification status").
TEST(FlowSolver, HydrostaticPressureOfASettledColumn2D) {
    SolverSettings s = water(2, 0.004);
    s.correction = KernelCorrection::none;
    s.material.plastic_viscosity = 2.0;
    s.wall_viscosity = 2e-3;
    const Real width = 0.1, dx = s.dx;
    FlowScene<2> scene;
    const Real surface = 25 * dx + 0.5 * dx;
    scene.fill_height = surface;
    const auto eos = TaitEquationOfState::from_fill_height(1000, s.coef_c, 9.81, surface);
    add_lattice_fill<2>(scene.fluid, {0.5 * dx, 0.5 * dx}, {width - 0.5 * dx, surface}, dx, surface,
                        eos, 9.81);
    scene.walls.add(sample_open_box_2d({0, 0, 0}, {width, 0.15, 0}, dx), 0);
    scene.parts.push_back({"tank", MotionSchedule::stationary()});
    scene.lower = {-0.02, -0.02};
    scene.upper = {0.12, 0.17};
    scene.body_force = {0, -9.81};
    FlowSolver<2> solver(std::move(scene), s);
    while (solver.time() < 1.0) {
        solver.step();
        ASSERT_FALSE(solver.check_stability()) << "step " << solver.steps();
    }

    int checked = 0;
    for (const PressureLayer& layer : hydrostatic_layers<2>(solver.fluid(), dx, 1000 * 9.81)) {
        EXPECT_NEAR(layer.mean, layer.expected, 0.05 * layer.expected) << "z = " << layer.z;
        ++checked;
    }
    EXPECT_GE(checked, 20);
}

} // namespace
} // namespace ecc
