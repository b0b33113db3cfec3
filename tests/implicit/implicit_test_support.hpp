#pragma once
// Scenes and settings the implicit viscous step's tests share.
#include <cmath>
#include <numbers>
#include <random>

#include "boundary/wall_sampling.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/flow_solver.hpp"

namespace ecc::test {

// A Newtonian liquid (rho0 = 1000, viscosity mu) with the pair-form viscous term and
// nothing else that acts on a shear flow: no artificial viscosity, tensile correction,
// XSPH or density filter.
inline SolverSettings pair_form_liquid(Real dx, Real mu, bool implicit) {
    SolverSettings s;
    s.dimension = 2;
    s.dx = dx;
    s.h = 1.3 * dx;
    s.rheology = RheologyModel::newtonian;
    s.material.density = 1000;
    s.material.plastic_viscosity = mu;
    s.artificial_viscosity = 0;
    s.tensile_correction = false;
    s.xsph_epsilon = 0;
    s.density_filter_interval = 0;
    s.viscous_form = ViscousForm::pair;
    s.implicit_viscosity = implicit;
    s.cg_tolerance = 1e-10;
    return s;
}

// The shear wave: a doubly periodic box of nx x ny particles at rest density, without
// gravity, moving with v_x = U sin(k y), k = 2 pi / (ny dx). The Navier-Stokes solution is
// U exp(-nu k^2 t) sin(k y) (a divergence-free flow with uniform pressure).
inline FlowScene<2> shear_wave(const SolverSettings& s, int nx, int ny, Real speed) {
    FlowScene<2> scene;
    scene.lower = {0, 0};
    scene.upper = {nx * s.dx, ny * s.dx};
    scene.periodic = {true, true};
    scene.fill_height = 0.04; // sets c0 = coef_c sqrt(g H_ref)
    scene.body_force = {0, 0};
    const auto eos = TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity,
                                                           scene.fill_height);
    add_lattice_fill<2>(scene.fluid, scene.lower, scene.upper, s.dx, scene.upper[1], eos, 0.0);
    const Real k = 2 * std::numbers::pi / scene.upper[1];
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        scene.fluid.v[0][a] = speed * std::sin(k * scene.fluid.x[1][a]);
    }
    return scene;
}

// The amplitude of the sin(k y) mode of v_x: sum m v_x sin(k y) / sum m sin^2(k y).
inline Real shear_wave_amplitude(const Particles& p, Real k) {
    Real projection = 0, norm = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        const Real s = std::sin(k * p.x[1][a]);
        projection += p.mass[a] * p.v[0][a] * s;
        norm += p.mass[a] * s * s;
    }
    return projection / norm;
}

// A tank (walls: floor and sides; in 3D `width` square) holding a column of liquid under
// gravity, with a disturbed velocity field; `mass_spread` varies the particle masses by up
// to that fraction (random, seeded), to exercise the mass weighting.
template <int D>
FlowScene<D> disturbed_tank(const SolverSettings& s, Real width, Real height, Real mass_spread) {
    FlowScene<D> scene;
    scene.fill_height = height;
    std::array<Real, D> fill_upper;
    fill_upper.fill(width);
    fill_upper[D - 1] = height;
    scene.lower.fill(-0.02);
    for (int d = 0; d < D; ++d) {
        scene.upper[d] = fill_upper[d] + 0.02;
    }
    scene.upper[D - 1] += height; // room to slosh
    const auto eos = TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, 9.81,
                                                           scene.fill_height);
    std::array<Real, D> origin{};
    add_lattice_fill<D>(scene.fluid, origin, fill_upper, s.dx, height, eos, 9.81);
    Vec3 box_upper{width, width, 0};
    box_upper[D - 1] = 2 * height;
    if constexpr (D == 2) {
        scene.walls.add(sample_open_box_2d({0, 0, 0}, box_upper, s.dx), 0);
    } else {
        scene.walls.add(sample_open_box_3d({0, 0, 0}, box_upper, s.dx), 0);
    }
    scene.parts.push_back({"tank", MotionSchedule::stationary()});
    scene.body_force.fill(0);
    scene.body_force[D - 1] = -9.81;
    std::mt19937_64 random(11);
    std::uniform_real_distribution<Real> u(-1, 1);
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            scene.fluid.v[d][a] = 0.05 * u(random);
        }
        scene.fluid.mass[a] *= 1 + mass_spread * u(random);
    }
    return scene;
}

} // namespace ecc::test
