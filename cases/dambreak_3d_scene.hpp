#pragma once
// The geometry of dambreak-3d (DualSPHysics's CaseDambreak): a tank 1.6 x 0.67 x 0.4 m, a
// water column 0.4 x 0.67 x 0.3 m against its x = 0 end, and a square obstacle
// 0.12 x 0.12 x 0.45 m standing on the floor with its lower corner at x = 0.9, y = 0.24.
// Shared by the case and the solver benchmark.
#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_sampling.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/flow_scene.hpp"
#include "solver/solver_settings.hpp"

namespace ecc {

// model.md section 4's single layer: the tank's open box and the obstacle's five faces.
inline void add_repulsive_walls(FlowScene<3>& scene, const Vec3& tank, const Vec3& lo,
                                const Vec3& hi, Real dx) {
    scene.walls.add(sample_open_box_3d({0, 0, 0}, tank, dx), 0);
    for (int axis = 0; axis < 2; ++axis) { // the four side faces, normals outward
        Vec3 face_lo = lo, face_hi = hi;
        face_hi[axis] = lo[axis];
        scene.walls.add(sample_axis_aligned_rectangle(axis, -1, face_lo, face_hi, dx), 1);
        face_lo[axis] = hi[axis];
        face_hi[axis] = hi[axis];
        scene.walls.add(sample_axis_aligned_rectangle(axis, +1, face_lo, face_hi, dx), 1);
    }
    Vec3 top_lo = lo;
    top_lo[2] = hi[2];
    scene.walls.add(sample_axis_aligned_rectangle(2, +1, top_lo, hi, dx), 1);
}

// With wall_model = dummy the tank is a dummy shell and the obstacle a solid dummy box
// (boundary/dummy_sampling.hpp).
inline FlowScene<3> dambreak_3d_scene(const SolverSettings& s) {
    constexpr Real length = 1.6, width = 0.67, height = 0.4;
    constexpr Real column_length = 0.4, column_height = 0.3;
    constexpr Real obstacle_x = 0.9, obstacle_y = 0.24, obstacle_side = 0.12,
                   obstacle_height = 0.45;
    const Real dx = s.dx;
    FlowScene<3> scene;
    scene.fill_bottom = 0;
    scene.fill_height = column_height;
    const auto eos = TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity,
                                                           column_height);
    add_lattice_fill<3>(scene.fluid, {0, 0, 0}, {column_length, width, column_height}, dx,
                        column_height, eos, s.gravity);

    const Vec3 lo{obstacle_x, obstacle_y, 0};
    const Vec3 hi{obstacle_x + obstacle_side, obstacle_y + obstacle_side, obstacle_height};
    if (s.wall_model == WallModel::dummy) {
        const int layers = dummy_layer_count(s.h, dx);
        scene.walls.add(dummy_open_box(3, {0, 0, 0}, {length, width, height}, dx, layers), 0);
        scene.walls.add(dummy_solid_box(lo, hi, dx, layers), 1);
    } else {
        add_repulsive_walls(scene, {length, width, height}, lo, hi, dx);
    }
    scene.parts.push_back({"tank", MotionSchedule::stationary()});
    scene.parts.push_back({"obstacle", MotionSchedule::stationary()});

    const Real margin = 4 * s.h;
    scene.lower = {-margin, -margin, -margin};
    scene.upper = {length + margin, width + margin, 2 * height};
    scene.body_force = {0, 0, -s.gravity};
    return scene;
}

// The case's settings (DualSPHysics's example): dp = 0.0085 m, h = 1.732 dp, cubic
// spline, water, artificial viscosity 0.1, coef_c 20, CFL 0.2.
inline SolverDefaults dambreak_3d_defaults() {
    SolverDefaults d = default_solver_settings(3);
    d.dx = 0.0085;
    d.h_over_dx = 1.732;
    d.t_end = 1.5;
    d.output_interval = 0.05;
    d.rheology = "newtonian";
    d.rho0 = 1000;
    d.mu_b = 1e-3;
    d.wall_viscosity = 1e-6;
    d.artificial_viscosity = 0.1;
    d.coef_c = 20;
    return d;
}

} // namespace ecc
