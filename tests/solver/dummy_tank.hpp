#pragma once
// A water column in an open tank with dummy walls, for the settled-column tests.
#include <array>

#include "boundary/dummy_sampling.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/flow_solver.hpp"

namespace ecc::test {

// `rows` rows at the settings' dx in a tank of width `width`, at the weakly compressible
// column's density; the lattice fills the tank's cells from the walls (fluid and dummies
// tile space). With `fill_width` the fluid fills x < fill_width only (a block against the
// wall at x = 0, its other side free).
template <int D>
FlowScene<D> dummy_tank(const SolverSettings& s, Real width, int rows, Real fill_width = 0) {
    const Real dx = s.dx, surface = rows * dx;
    FlowScene<D> scene;
    scene.fill_height = surface;
    const auto eos = TaitEquationOfState::from_fill_height(1000, s.coef_c, 9.81, surface);
    std::array<Real, D> lower{}, upper;
    upper.fill(width);
    upper[D - 1] = surface;
    if (fill_width > 0) {
        upper[0] = fill_width;
    }
    add_lattice_fill<D>(scene.fluid, lower, upper, dx, surface, eos, 9.81);
    Vec3 box_upper{width, width, width};
    box_upper[D - 1] = 1.5 * surface;
    scene.walls.add(dummy_open_box(D, {0, 0, 0}, box_upper, dx, dummy_layer_count(s.h, dx)), 0);
    scene.parts.push_back({"tank", MotionSchedule::stationary()});
    scene.lower.fill(-0.05);
    scene.upper.fill(width + 0.05);
    scene.upper[D - 1] = 2 * surface;
    scene.body_force.fill(0);
    scene.body_force[D - 1] = -9.81;
    return scene;
}

} // namespace ecc::test
