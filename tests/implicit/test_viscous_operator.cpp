// The implicit viscous step's matrix (solver/viscous_system.hpp) on real particle
// configurations with walls: symmetric and positive definite with the mass weighting, and
// the same viscous and friction accelerations as the explicit pair form.
#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "implicit_test_support.hpp"

namespace ecc {
namespace {

// Cross material (mu_eff from 17 to 17000 Pa s over the disturbed flow), nu_w = 0.55.
SolverSettings cross_pair_settings(Real dx, bool implicit, int dimension = 2) {
    SolverSettings s = test::pair_form_liquid(dx, 17, implicit);
    s.dimension = dimension;
    s.rheology = RheologyModel::cross;
    s.material = RheologyParameters{};
    s.material.density = 2065;
    s.wall_viscosity = 0.55;
    return s;
}

// A channel periodic along x between a floor and a ceiling (each sampled once per period).
FlowScene<2> periodic_channel(const SolverSettings& s) {
    const Real length = 0.02, height = 0.015;
    FlowScene<2> scene;
    scene.lower = {0, -0.005};
    scene.upper = {length, height + 0.005};
    scene.periodic = {true, false};
    scene.fill_height = height;
    scene.body_force = {0.5, 0};
    const auto eos =
        TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, 9.81, height);
    add_lattice_fill<2>(scene.fluid, {0, 0}, {length, height}, s.dx, height, eos, 0.0);
    scene.walls.add(sample_segment({0, 0, 0}, {length - s.dx, 0, 0}, s.dx, {0, 1, 0}), 0);
    scene.walls.add(sample_segment({0, height, 0}, {length - s.dx, height, 0}, s.dx, {0, -1, 0}),
                    0);
    scene.parts.push_back({"walls", MotionSchedule::stationary()});
    std::mt19937_64 random(5);
    std::uniform_real_distribution<Real> u(-1, 1);
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        scene.fluid.v[0][a] = 0.02 * u(random);
        scene.fluid.v[1][a] = 0.02 * u(random);
        scene.fluid.mass[a] *= 1 + 0.2 * u(random);
    }
    return scene;
}

template <int D = 2>
using Vectors = std::array<AlignedVector<Real>, D>;

Vectors<> random_vectors(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::normal_distribution<Real> normal;
    Vectors<> v;
    for (auto& c : v) {
        c.resize(n);
        for (auto& x : c) {
            x = normal(random);
        }
    }
    return v;
}

template <int D>
Vectors<D> product(const ViscousSystem<D>& system, const std::type_identity_t<Vectors<D>>& x) {
    constexpr int stride = ViscousSystem<D>::stride;
    Vectors<D> y;
    for (auto& c : y) {
        c.resize(system.size());
    }
    // x interleaved, as the rows read it, padded with 0
    AlignedVector<Real> rows(stride * system.size(), 0);
    for (std::size_t a = 0; a < system.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            rows[stride * a + d] = x[d][a];
        }
    }
    std::array<Real, D> row;
    for (std::size_t a = 0; a < system.size(); ++a) {
        system.row(a, rows.data(), row);
        for (int d = 0; d < D; ++d) {
            y[d][a] = row[d];
        }
    }
    return y;
}

Real dot(const Vectors<>& x, const Vectors<>& y) {
    Real s = 0;
    for (int d = 0; d < 2; ++d) {
        for (std::size_t a = 0; a < x[d].size(); ++a) {
            s += x[d][a] * y[d][a];
        }
    }
    return s;
}

void expect_symmetric_positive_definite(FlowScene<2> scene, const SolverSettings& s) {
    // At rest on the right (mu_eff -> mu_0), sheared on the left: a yield surface.
    const Real middle = 0.5 * (scene.lower[0] + scene.upper[0]);
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
        if (scene.fluid.x[0][a] > middle) {
            scene.fluid.v[0][a] = scene.fluid.v[1][a] = 0;
        }
    }
    FlowSolver<2> solver(std::move(scene), s);
    solver.evaluate(); // mu_eff from pass 1, the grids current
    const auto& mu = solver.fields().mu_eff;
    ASSERT_GT(*std::max_element(mu.begin(), mu.end()),
              100 * *std::min_element(mu.begin(), mu.end())); // a real spread of mu_eff
    ViscousSystem<2> system;
    const Real tau = 1e-3;
    system.assemble(solver.viscous_coefficients(), solver.fluid().mass, tau);
    ASSERT_GT(system.entries(), 10 * system.size());
    const Particles& p = solver.fluid();
    for (std::size_t a = 0; a < p.size(); ++a) {
        // The diagonal is m_a plus the row's weights plus tau m_a |c_a|, all >= 0.
        ASSERT_GE(system.diagonal(a), p.mass[a]) << a;
    }

    for (std::uint64_t trial = 0; trial < 5; ++trial) {
        const Vectors<> x = random_vectors(p.size(), 2 * trial + 1);
        const Vectors<> y = random_vectors(p.size(), 2 * trial + 2);
        const Vectors<> ax = product(system, x), ay = product(system, y);
        // Symmetric to round-off: the sums of about entries() products of similar size.
        const Real scale = std::sqrt(dot(x, x) * dot(ay, ay));
        EXPECT_NEAR(dot(x, ay), dot(y, ax), 1e-12 * scale);
        // x.Ax = sum m_a x_a^2 (1 + tau |c_a|) + 1/2 sum w_ab (x_a - x_b)^2 > sum m_a x_a^2.
        Real mass_norm = 0;
        for (int d = 0; d < 2; ++d) {
            for (std::size_t a = 0; a < p.size(); ++a) {
                mass_norm += p.mass[a] * x[d][a] * x[d][a];
            }
        }
        EXPECT_GT(dot(x, ax), mass_norm);
    }
}

TEST(ViscousSystem, SymmetricPositiveDefiniteInATankWithWalls) {
    const SolverSettings s = cross_pair_settings(0.002, true);
    expect_symmetric_positive_definite(test::disturbed_tank<2>(s, 0.06, 0.04, 0.2), s);
}

TEST(ViscousSystem, SymmetricPositiveDefiniteInAPeriodicChannel) {
    const SolverSettings s = cross_pair_settings(0.001, true);
    expect_symmetric_positive_definite(periodic_channel(s), s);
}

// (A v - M v - wall part)_a = -tau m_a (viscous + friction acceleration)_a: the matrix and
// the explicit pair form (force_pass) compute the same accelerations, walls included; in
// 3D the rows read padded 4-component vectors (ViscousSystem::stride).
template <int D>
void expect_the_explicit_pair_form_and_wall_friction(Real dx, Real width, Real height) {
    const SolverSettings explicit_settings = cross_pair_settings(dx, false, D);
    const SolverSettings implicit_settings = cross_pair_settings(dx, true, D);
    FlowScene<D> scene = test::disturbed_tank<D>(explicit_settings, width, height, 0.2);
    // A tank sliding along x, so that the friction's right-hand side is exercised too.
    scene.parts[0].motion = MotionSchedule::translation({0.03, 0, 0}, 0);
    FlowSolver<D> with_viscous(FlowScene<D>(scene), explicit_settings);
    FlowSolver<D> without(std::move(scene), implicit_settings);
    with_viscous.evaluate();
    without.evaluate();
    const Particles& p = without.fluid();
    ASSERT_EQ(with_viscous.fluid().id, p.id); // the same order after the same sort

    ViscousSystem<D> system;
    const Real tau = 1e-4;
    system.assemble(without.viscous_coefficients(), p.mass, tau);
    Vectors<D> v;
    for (int d = 0; d < D; ++d) {
        v[d] = p.v[d];
    }
    const Vectors<D> av = product(system, v);
    Real scale = 0, wall_rhs = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            scale = std::max(
                scale, std::abs((*with_viscous.fields().dv[d])[a] - (*without.fields().dv[d])[a]));
            wall_rhs = std::max(wall_rhs, std::abs(system.wall_rhs(d)[a]));
        }
    }
    ASSERT_GT(scale, 1.0);  // the viscous accelerations are large (m/s^2)
    ASSERT_GT(wall_rhs, 0); // and the moving walls enter the right-hand side
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            const Real explicit_viscous =
                (*with_viscous.fields().dv[d])[a] - (*without.fields().dv[d])[a];
            const Real from_matrix =
                -(av[d][a] - p.mass[a] * v[d][a] - system.wall_rhs(d)[a]) / (tau * p.mass[a]);
            // Two summation orders of the same terms: round-off, far below 1e-9 of the
            // largest viscous acceleration.
            ASSERT_NEAR(from_matrix, explicit_viscous, 1e-9 * scale)
                << "particle " << a << " axis " << d;
        }
    }
}

TEST(ViscousSystem, MatchesTheExplicitPairFormAndWallFriction) {
    expect_the_explicit_pair_form_and_wall_friction<2>(0.002, 0.06, 0.04);
}

TEST(ViscousSystem, MatchesTheExplicitPairFormAndWallFrictionIn3d) {
    expect_the_explicit_pair_form_and_wall_friction<3>(0.004, 0.06, 0.04);
}

} // namespace
} // namespace ecc
