// The fibre links' backward-Euler step (fibres/implicit_links.hpp), on chains alone (no
// fluid, no gravity), inside the predictor-corrector as FlowSolver::step runs it with
// nothing else acting: predict v* = v^n + link step over dt/2 at x^n, x* = x^n + dt/2 v^n;
// correct v^(n+1) = v^n + link step over dt at x*, x^(n+1) = x^n + dt v*.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "fibre_test_support.hpp"
#include "fibres/implicit_links.hpp"
#include "fibres/link_forces.hpp"
#include "link_chain_support.hpp"

namespace {

using ecc::AlignedVector;
using ecc::Particles;
using ecc::Real;
using ecc::testing::link_length;
using ecc::testing::straight_chain;

constexpr Real r0 = ecc::testing::link_rest_length;
constexpr Real mortar_mass = ecc::testing::mortar_particle_mass;
constexpr std::array<Real, 3> no_periods{};

Real axial_stiffness() {
    return ecc::testing::default_axial_stiffness();
}

// The explicit fibre-link step of model.md section 6 for this chain, C sqrt(m r0 / EA).
Real link_step(Real coefficient) {
    return coefficient * std::sqrt(mortar_mass * r0 / axial_stiffness());
}

// Kinetic energy plus the strain energy EA / (2 r0) (r - r0)^2 of the stretched links.
Real energy(const Particles& p) {
    Real e = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < 3; ++d) {
            e += 0.5 * p.mass[a] * p.v[d][a] * p.v[d][a];
        }
    }
    for (const ecc::FibreLink& l : p.links.all()) {
        const Real stretch = std::max(link_length(p, l) - l.rest_length, Real{0});
        e += 0.5 * axial_stiffness() / l.rest_length * stretch * stretch;
    }
    return e;
}

// One predictor-corrector step with the links' implicit step only (header comment).
void step(Particles& p, Real dt) {
    const Particles start = p;
    ecc::apply_implicit_link_step<3>(p, axial_stiffness(), no_periods, 0.5 * dt);
    const Particles predicted_velocity = p;
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < 3; ++d) {
            p.x[d][a] = start.x[d][a] + 0.5 * dt * start.v[d][a];
            p.v[d][a] = start.v[d][a];
        }
    }
    ecc::apply_implicit_link_step<3>(p, axial_stiffness(), no_periods, dt);
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < 3; ++d) {
            p.x[d][a] = start.x[d][a] + dt * predicted_velocity.v[d][a];
        }
    }
}

// Over a short interval the step is the explicit one: dv = tau T / m + O(tau^2 omega^2).
TEST(ImplicitLinks, ReducesToTheExplicitTensionOverAShortInterval) {
    const std::array<Real, 3> axis{1.0 / 3, 2.0 / 3, 2.0 / 3};
    Particles p = straight_chain(7, 1.01 * r0, axis);
    std::array<AlignedVector<Real>, 3> acceleration;
    for (auto& a : acceleration) {
        a.assign(p.size(), 0);
    }
    ecc::add_link_accelerations<3>(p, axial_stiffness(),
                                   {&acceleration[0], &acceleration[1], &acceleration[2]});
    const Real tau = link_step(1e-3); // omega tau ~ 1e-3
    ecc::apply_implicit_link_step<3>(p, axial_stiffness(), no_periods, tau);
    const Real end = std::abs(acceleration[0][0]) * tau;
    ASSERT_GT(end, 0);
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < 3; ++d) {
            EXPECT_NEAR(p.v[d][a], tau * acceleration[d][a], 1e-5 * end) << a << " " << d;
        }
    }
}

// The link forces are internal: sum_a m_a dv_a = 0 (to round-off) for a bent chain with
// stretched and slack links and arbitrary velocities; a wholly slack chain keeps its
// velocities exactly.
TEST(ImplicitLinks, ConservesLinearMomentumAndLeavesSlackChainsAlone) {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<Real> u(-1, 1);
    Particles p = straight_chain(7, r0, {1, 0, 0});
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < 3; ++d) {
            p.x[d][a] += 0.2 * r0 * u(random);
            p.v[d][a] = u(random);
        }
    }
    int stretched = 0;
    for (const ecc::FibreLink& l : p.links.all()) {
        stretched += link_length(p, l) > r0 ? 1 : 0;
    }
    ASSERT_GT(stretched, 0);
    ASSERT_LT(stretched, 6);
    auto momentum = [](const Particles& q) {
        std::array<Real, 3> m{};
        for (std::size_t a = 0; a < q.size(); ++a) {
            for (int d = 0; d < 3; ++d) {
                m[d] += q.mass[a] * q.v[d][a];
            }
        }
        return m;
    };
    const std::array<Real, 3> before = momentum(p);
    const Particles start = p;
    ecc::apply_implicit_link_step<3>(p, axial_stiffness(), no_periods, link_step(5));
    Real change = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < 3; ++d) {
            change = std::max(change, std::abs(p.v[d][a] - start.v[d][a]));
        }
    }
    ASSERT_GT(change, 0.01); // the stretched links act
    const std::array<Real, 3> after = momentum(p);
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(after[d], before[d], 1e-12 * mortar_mass * p.size());
    }

    Particles slack = straight_chain(7, 0.9 * r0, {0, 1, 0});
    slack.v[2][3] = 0.5;
    const Particles slack_start = slack;
    ecc::apply_implicit_link_step<3>(slack, axial_stiffness(), no_periods, link_step(5));
    for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(slack.v[d], slack_start.v[d]);
    }
}

// Two particles on one stretched link: over 1000 periods of the link the energy never
// exceeds its initial value, at the explicit fibre-link step (omega dt = 0.2 sqrt 2, where
// the explicit midpoint rule gains (omega dt)^4 / 4 a step) and at 10 and 100 times it
// (the implicit step has no limit), and it decays: backward Euler damps the link's axial
// oscillation. (Within a step the energy can rise: a link slack at the evaluation gets no
// force and no stiffness, so a step in which it goes taut adds its strain energy
// unopposed; the following steps take that out again.)
TEST(ImplicitLinks, LinkOscillationEnergyStaysBoundedAndDecaysAtAnyStep) {
    const Real omega = std::sqrt(2 * axial_stiffness() / (r0 * mortar_mass)); // k / (m / 2)
    const Real period = 2 * std::numbers::pi / omega;
    for (const Real coefficient : {0.2, 2.0, 20.0}) {
        for (const Real strain : {0.01, 0.1}) {
            Particles p = straight_chain(2, (1 + strain) * r0, {1, 0, 0});
            const Real dt = link_step(coefficient);
            const auto steps = static_cast<long>(1000 * period / dt) + 1;
            const Real initial = energy(p);
            Real largest = 0;
            for (long s = 0; s < steps; ++s) {
                step(p, dt);
                largest = std::max(largest, energy(p));
            }
            EXPECT_LE(largest, initial) << "C = " << coefficient << ", strain " << strain;
            EXPECT_LT(energy(p), 0.5 * initial) << "C = " << coefficient << ", strain " << strain;
        }
    }
}

// A chain stretched by 1 % along a tilted line and released, at 10 times the explicit
// fibre-link step, over 2000 steps (~140 periods of a link): its energy never exceeds the
// initial strain energy and falls below 1 % of it (a tension-only chain need not end at
// its rest length: links that go slack coast, and the chain may fold along its line, as
// the explicit tests show), so no link ever stretches beyond what that energy allows in
// one link (sqrt(n - 1) times the strain), and every particle stays on the line.
TEST(ImplicitLinks, AStretchedChainReleasesItsTensionAndStaysOnItsLine) {
    constexpr int n = 7;
    constexpr Real strain = 0.01;
    const std::array<Real, 3> axis{1.0 / 3, 2.0 / 3, 2.0 / 3};
    Particles p = straight_chain(n, (1 + strain) * r0, axis);
    const std::array<Real, 3> origin{p.x[0][0], p.x[1][0], p.x[2][0]};
    const Real initial = energy(p);
    Real longest = 0, largest_energy = 0;
    for (int s = 0; s < 2000; ++s) {
        step(p, link_step(2.0));
        largest_energy = std::max(largest_energy, energy(p));
        for (const ecc::FibreLink& l : p.links.all()) {
            longest = std::max(longest, link_length(p, l));
        }
    }
    EXPECT_LE(largest_energy, initial);
    EXPECT_LT(energy(p), 0.01 * initial);
    EXPECT_LE(longest, r0 * (1 + std::sqrt(n - 1.0) * strain));
    Real deviation = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        std::array<Real, 3> r;
        Real along = 0;
        for (int d = 0; d < 3; ++d) {
            r[d] = p.x[d][a] - origin[d];
            along += r[d] * axis[d];
        }
        for (int d = 0; d < 3; ++d) {
            deviation = std::max(deviation, std::abs(r[d] - along * axis[d]));
        }
    }
    EXPECT_LT(deviation, 1e-9 * 0.012); // round-off of the tilted directions
}

// A fibre of the U-box under the implicit pressure (t = 0.214 s, dt 0.74 ms, fibre_mass =
// own_volume: 4.2e-9 kg a particle), as the run recorded it: links 1 and 4 barely taut
// (2.0000009 and 2.0144 mm), 3 and 6 slack. tau^2 EA / r0 is 3e6 times a particle's mass;
// the 3x3 cofactor inverse of a pivot block then lost the rigid motion of the sub-chain
// 0-2 and gave it 11.5 m/s out of velocities of 0.2 m/s. The momentum stays (to rounding)
// and the change is that of the links' few-micrometre stretches: under 0.1 m/s.
TEST(ImplicitLinks, ALightFibreAtTheImplicitPressuresStepKeepsItsMomentum) {
    struct Node {
        Real mass;
        std::array<Real, 3> x, v;
    };
    const Node chain[] = {
        {4.2276977942826264e-09,
         {0.085768477362970039, 0.045314292067766215, 0.25004443308354357},
         {-0.010215575715450816, 0.013603510477964435, -0.17155122958190941}},
        {4.2277447284815651e-09,
         {0.084439790019135902, 0.046786999497646704, 0.24978806149350338},
         {-0.010444632828537539, 0.014057843204137672, -0.17892141016455129}},
        {4.227791666849184e-09,
         {0.083736750188410564, 0.047626698906353827, 0.24809281448177917},
         {-0.0072998614260885537, 0.011591508205122409, -0.20182737000165277}},
        {4.2278386093861778e-09,
         {0.083047990842429656, 0.048453989023260854, 0.24640725767021557},
         {0.0013460069112411282, 0.0016127555054571961, -0.18914455324803262}},
        {4.2278855560932413e-09,
         {0.082268300890708509, 0.049378539791747819, 0.24479633319992589},
         {0.0043343487393839612, -0.00061673822072542603, -0.20991082170639758}},
        {4.2279325069710686e-09,
         {0.081283118759764322, 0.050533903394258194, 0.24346528670394324},
         {0.0026639128669775423, 0.0024093802351059786, -0.22977317770530545}},
        {4.2279794620203553e-09,
         {0.080420371795402928, 0.051557674805645694, 0.24197955821225006},
         {0.010862896311115314, -0.006706335444027346, -0.22405041788964292}},
    };
    Particles p(3);
    for (const Node& n : chain) {
        const ecc::ParticleIndex a = p.add(ecc::Kind::fibre, n.x, 2065, n.mass, 0);
        for (int d = 0; d < 3; ++d) {
            p.v[d][a] = n.v[d];
        }
        if (a > 0) {
            p.links.add(a - 1, a, r0);
        }
    }
    const Particles start = p;
    ecc::apply_implicit_link_step<3>(p, 51.128477959377804, no_periods, 0.00074192905024424681);
    std::array<Real, 3> momentum{};
    Real mass = 0, largest = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        mass += p.mass[a];
        for (int d = 0; d < 3; ++d) {
            const Real dv = p.v[d][a] - start.v[d][a];
            momentum[d] += p.mass[a] * dv;
            largest = std::max(largest, std::abs(dv));
        }
    }
    for (int d = 0; d < 3; ++d) {
        EXPECT_LT(std::abs(momentum[d]) / mass, 1e-9) << "axis " << d;
    }
    EXPECT_LT(largest, 0.1);
}

} // namespace
