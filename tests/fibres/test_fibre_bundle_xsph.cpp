// A bundle of fibres at rest in mortar at rest (3D, periodic, no gravity), one link of one
// fibre stretched by 1 %: the link's spring energy is the only energy the scene has, so no
// particle may get faster than that energy allows. Regression test of the U-box's speed
// spikes (35 m/s at default resolution, 100 m/s at dx = 8 mm, within 10 ms): fibre particles
// carry a mortar particle's volume (model.md section 5) but sit r0_f = dx/2 or less apart, so
// their kernel sum S_a reaches ~2.2; the XSPH sum, unnormalised, then moved such a particle
// against its own velocity relative to its neighbours (eps (S_a - V_a W(0)) > 1 with eps =
// 0.5), and a stretched link grew exponentially instead of relaxing
// (solver/force_pass.hpp normalises the XSPH sum by S_a).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "fibres/fibre_parameters.hpp"
#include "scene/lattice_fill.hpp"
#include "solver/flow_solver.hpp"

namespace ecc {
namespace {

constexpr Real dx = 0.004;          // the 3D cases' spacing [m]
constexpr Real r0 = 0.002;          // the default link rest length L_f / 6 [m]
constexpr int cells = 10;           // the periodic cube, cells x dx a side (>= 3 (2h + skin))
constexpr Real link_strain = 0.01;  // the one stretched link
constexpr int fibres_in_bundle = 4; // parallel, 1 mm = d_min = dx/4 apart

// The case settings (model.md defaults: Cross ECC, h = 1.5 dx, shepard correction,
// artificial viscosity, tensile correction, XSPH 0.5, density filter) with the implicit
// pair-form viscous step the U-box was run with.
SolverSettings case_settings(bool implicit_links) {
    SolverSettings s;
    s.dimension = 3;
    s.dx = dx;
    s.h = 1.5 * dx;
    s.viscous_form = ViscousForm::pair;
    s.implicit_viscosity = true;
    s.implicit_fibre_links = implicit_links;
    return s;
}

// The mortar lattice of the cube and the bundle: fibres along x, centred in the cube, their
// lines at (y, z) = centre + (+-0.5, +-0.5) mm, between lattice planes (>= 2.1 mm from any
// mortar particle). The first link of fibre 0 is 1 % longer than r0.
FlowScene<3> bundle_scene(const SolverSettings& s) {
    FlowScene<3> scene;
    const Real side = cells * dx;
    scene.lower = {0, 0, 0};
    scene.upper = {side, side, side};
    scene.periodic = {true, true, true};
    scene.fill_height = 0.3; // H_ref: c0 as in the U-box (fill H0 = 300 mm)
    scene.body_force = {0, 0, 0};
    const auto eos = TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity,
                                                           scene.fill_height);
    add_lattice_fill<3>(scene.fluid, scene.lower, scene.upper, dx, side, eos, 0.0);
    const Real mass = s.material.density * dx * dx * dx; // fibre_mass = mortar
    const Real centre = 5 * dx;                          // a lattice-cell corner
    for (int f = 0; f < fibres_in_bundle; ++f) {
        const Real y = centre + (f % 2 == 0 ? -0.0005 : 0.0005);
        const Real z = centre + (f / 2 == 0 ? -0.0005 : 0.0005);
        ParticleIndex previous = 0;
        for (int k = 0; k < 7; ++k) {
            const Real stretch = f == 0 && k > 0 ? link_strain * r0 : 0;
            const std::array<Real, 3> x{centre + (k - 3) * r0 + stretch, y, z};
            const ParticleIndex a = scene.fluid.add(Kind::fibre, x, s.material.density, mass, f);
            if (k > 0) {
                scene.fluid.links.add(previous, a, r0);
            }
            previous = a;
        }
    }
    scene.fibres = FibreParameters{}; // PVA: EA = E_f pi d_f^2 / 4 = 51 N
    return scene;
}

Real largest_speed(const Particles& p) {
    Real largest = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        largest = std::max(largest, std::hypot(p.v[0][a], p.v[1][a], p.v[2][a]));
    }
    return largest;
}

void expect_speeds_bounded_by_the_link_energy(bool implicit_links) {
    const SolverSettings s = case_settings(implicit_links);
    FlowSolver<3> solver(bundle_scene(s), s);
    solver.evaluate();
    // The precondition of the old failure: a fibre particle whose XSPH weights (the kernel
    // sum without its own term) exceed 1 / eps.
    const Particles& p = solver.fluid();
    const Real self_weight = CubicSplineKernel<3>(s.h).value(0) * dx * dx * dx;
    Real largest_sum = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        largest_sum = std::max(largest_sum, solver.fields().shepard[a] - self_weight);
    }
    ASSERT_GT(s.xsph_epsilon * largest_sum, 1.0);

    // The bound. Initially everything is at rest at rho0 (pressure 0), so the mechanical
    // energy is the stretched link's 1/2 (EA / r0) (0.01 r0)^2 = 5.1e-6 J alone; the
    // viscous and artificial-viscosity terms dissipate, the link force conserves (explicit)
    // or dissipates (backward Euler) and the pressure stays ~0, so no particle's 1/2 m v^2
    // can exceed it: |v| <= sqrt(EA r0 / m) 0.01 = 0.28 m/s (m = rho0 dx^3). Measured with
    // the normalised XSPH: 0.10 (implicit links) and 0.19 m/s (explicit); without it the
    // explicit-link run stopped at step 204 with a density out of range.
    const Real stiffness = FibreParameters{}.axial_stiffness();
    const Real mass = s.material.density * dx * dx * dx;
    const Real bound = link_strain * std::sqrt(stiffness * r0 / mass);
    Real largest = 0;
    while (solver.time() < 0.01) { // the U-box's spikes grew to 10-100 m/s within 10 ms
        solver.step();
        const auto problem = solver.check_stability();
        ASSERT_FALSE(problem) << "step " << solver.steps() << ": " << problem->reason;
        largest = std::max(largest, largest_speed(solver.fluid()));
    }
    ::testing::Test::RecordProperty("largest_speed_m_s", std::to_string(largest));
    ::testing::Test::RecordProperty("bound_m_s", std::to_string(bound));
    EXPECT_LT(largest, bound) << "over " << solver.steps() << " steps";
}

TEST(FibreBundleXsph, SpeedStaysWithinTheStretchedLinkEnergyWithImplicitLinks) {
    expect_speeds_bounded_by_the_link_energy(true);
}

TEST(FibreBundleXsph, SpeedStaysWithinTheStretchedLinkEnergyWithExplicitLinks) {
    expect_speeds_bounded_by_the_link_energy(false);
}

} // namespace
} // namespace ecc
