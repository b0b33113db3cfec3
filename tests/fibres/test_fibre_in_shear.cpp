// A fibre in simple shear flow of the SPH fluid (2D): it rotates toward the flow
// direction, as Jeffery's (1922) orbit of a slender rod says. For an infinitely slender
// rod the angle phi from the flow direction obeys d phi/dt = -gdot sin^2 phi, so a rod
// starting across the flow (phi0 = 90 deg) follows cot phi = gdot t. The SPH fibre is a
// chain of fluid particles tied by tension-only links (model.md section 5); it must turn
// the same way, at the same rate.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fibres/fibre_parameters.hpp"
#include "scene/periodic_channel.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_test_support.hpp"

namespace ecc {
namespace {

// The angle of the fibre's end-to-end vector from +x, in (0, pi).
Real fibre_angle(const Particles& p, std::int32_t fibre) {
    std::size_t first = p.size(), last = p.size();
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.fibre_id[a] != fibre) {
            continue;
        }
        if (first == p.size() || p.id[a] < p.id[first]) {
            first = a;
        }
        if (last == p.size() || p.id[a] > p.id[last]) {
            last = a;
        }
    }
    const Real period = 0.03; // the channel's length
    Real dx = p.x[0][last] - p.x[0][first];
    dx -= period * std::round(dx / period); // the fibre may straddle the periodic boundary
    const Real dz = p.x[1][last] - p.x[1][first];
    return std::atan2(std::abs(dz), dz >= 0 ? dx : -dx);
}

TEST(FibreInShear, RotatesTowardTheFlowAsJefferysSlenderRod) {
    // Scale-free choices for speed: dx = 1 mm, a 6 mm fibre of 7 particles (r0_f = dx)
    // across a 30 mm gap, a viscous liquid (nu = 1e-3 m^2/s, particle Reynolds number
    // gdot L_f^2 / nu = 0.14), and a fibre stiffness EA = 3.6 N whose link time step is
    // about the viscous one (the viscous stretching force, ~mu gdot L_f = 0.02 N/m here,
    // strains the links by < 1 %, so the fibre stays inextensible).
    SolverSettings s = test::water(2, 0.001);
    s.correction = KernelCorrection::gradient;
    s.material.plastic_viscosity = 1.0;
    s.artificial_viscosity = 0;
    s.wall_viscosity = 2e-3;
    s.sphysics_depth_ramp = false;
    s.coef_c = 4;
    const Real gdot = 4.0, height = 0.03;
    ChannelGeometry channel;
    channel.length = 0.03;
    channel.height = height;
    channel.dx = s.dx;
    channel.top_speed = gdot * height;
    const auto eos = TaitEquationOfState::from_fill_height(1000, s.coef_c, s.gravity, height);
    FlowScene<2> scene = periodic_channel<2>(channel, eos, s.h);
    // Simple shear from the start, and the lattice column x = 15.5 mm, rows 12..18, made
    // the fibre (centred at z = 15.5 mm).
    Particles& p = scene.fluid;
    std::vector<ParticleIndex> chain;
    for (std::size_t a = 0; a < p.size(); ++a) {
        p.v[0][a] = gdot * p.x[1][a];
        const long column = std::lround(p.x[0][a] / s.dx - 0.5);
        const long row = std::lround(p.x[1][a] / s.dx - 0.5);
        if (column == 15 && row >= 12 && row <= 18) {
            p.kind[a] = Kind::fibre;
            p.fibre_id[a] = 0;
            chain.push_back(static_cast<ParticleIndex>(a));
        }
    }
    ASSERT_EQ(chain.size(), 7u);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        p.links.add(chain[k], chain[k + 1], s.dx);
    }
    FibreParameters fibre;
    fibre.length = 6 * s.dx;
    fibre.modulus = 3e9; // EA = 3.6 N
    scene.fibres = fibre;
    FlowSolver<2> solver(std::move(scene), s);

    const Real phi0 = fibre_angle(solver.fluid(), 0);
    ASSERT_NEAR(phi0, std::numbers::pi / 2, 1e-9);
    const Real t_end = 0.25; // gdot t = 1: Jeffery's rod is at 45 degrees
    while (solver.time() < t_end) {
        solver.step();
        const auto problem = solver.check_stability();
        ASSERT_FALSE(problem) << "step " << solver.steps() << ": " << problem->reason << ": "
                              << problem->detail;
    }
    const Real phi = fibre_angle(solver.fluid(), 0);
    const Real jeffery = std::atan2(1.0, gdot * solver.time()); // cot phi = gdot t
    const Real turned = phi0 - phi, expected = phi0 - jeffery;
    RecordProperty("turned_deg", std::to_string(turned * 180 / std::numbers::pi));
    RecordProperty("jeffery_deg", std::to_string(expected * 180 / std::numbers::pi));
    // The sign and the rate: within 10 % of the slender rod's rotation (measured 45.7 deg
    // against 45.0). The issue asks for the order of magnitude; 10 % leaves room for the
    // finite aspect ratio (Jeffery's rate for an ellipsoid of aspect ratio r carries the
    // factor r^2 / (r^2 + 1): 0.97 for r = L_f / dx = 6) and the chain's discreteness.
    EXPECT_NEAR(turned, expected, 0.1 * expected) << "turned " << turned << " rad";
}

} // namespace
} // namespace ecc
