// The tension-only link force and the fibre-link time step (model.md sections 5 and 6), on
// chains alone: no fluid, no gravity.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "fibre_test_support.hpp"
#include "fibres/fibre_statistics.hpp"
#include "fibres/link_forces.hpp"
#include "link_chain_support.hpp"
#include "time/time_step.hpp"

namespace {

using ecc::AlignedVector;
using ecc::Kind;
using ecc::Particles;
using ecc::Real;
using ecc::testing::link_length;
using ecc::testing::straight_chain;

constexpr Real r0 = ecc::testing::link_rest_length;
constexpr Real mortar_mass = ecc::testing::mortar_particle_mass;

Real axial_stiffness() {
    return ecc::testing::default_axial_stiffness();
}

constexpr std::array<Real, 3> tilted_axis{1.0 / 3, 2.0 / 3, 2.0 / 3};

struct Accelerations {
    std::array<AlignedVector<Real>, 3> values;
    explicit Accelerations(std::size_t n) {
        for (auto& v : values) {
            v.assign(n, 0);
        }
    }
    std::array<AlignedVector<Real>*, 3> pointers() { return {&values[0], &values[1], &values[2]}; }
};

Accelerations link_accelerations(const Particles& p) {
    Accelerations a(p.size());
    ecc::add_link_accelerations<3>(p, axial_stiffness(), a.pointers());
    return a;
}

// The largest distance of a particle from the chain's initial line (through the first
// particle's start, along `axis`).
Real lateral_deviation(const Particles& p, const std::array<Real, 3>& origin,
                       const std::array<Real, 3>& axis) {
    Real largest = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        std::array<Real, 3> r;
        Real along = 0;
        for (int d = 0; d < 3; ++d) {
            r[d] = p.x[d][a] - origin[d];
            along += r[d] * axis[d];
        }
        Real off2 = 0;
        for (int d = 0; d < 3; ++d) {
            off2 += (r[d] - along * axis[d]) * (r[d] - along * axis[d]);
        }
        largest = std::max(largest, std::sqrt(off2));
    }
    return largest;
}

TEST(LinkTension, PullsOnlyWhenStretched) {
    const Real ea = axial_stiffness();
    EXPECT_DOUBLE_EQ(ecc::link_tension(1.01 * r0, r0, ea), ea * (1.01 * r0 / r0 - 1));
    EXPECT_EQ(ecc::link_tension(r0, r0, ea), 0.0);
    EXPECT_EQ(ecc::link_tension(0.5 * r0, r0, ea), 0.0);
}

TEST(LinkForces, AStretchedLinkPullsItsEndsTogetherWithEqualAndOppositeForces) {
    Particles p(3);
    const std::array<Real, 3> a{0, 0, 0}, b{0.0012, 0.0016, 0.0009}; // |b - a| = 2.2 mm
    p.add(Kind::fibre, a, 2065, 0.1, 0);
    p.add(Kind::fibre, b, 2065, 0.3, 0);
    p.links.add(0, 1, r0);
    const Accelerations acc = link_accelerations(p);
    const Real length = std::sqrt(0.0012 * 0.0012 + 0.0016 * 0.0016 + 0.0009 * 0.0009);
    const Real tension = axial_stiffness() * (length / r0 - 1);
    for (int d = 0; d < 3; ++d) {
        const Real unit = (b[d] - a[d]) / length;
        EXPECT_NEAR(acc.values[d][0], tension * unit / 0.1, 1e-9 * tension / 0.1);
        EXPECT_NEAR(0.1 * acc.values[d][0] + 0.3 * acc.values[d][1], 0.0, 1e-12 * tension);
    }
}

TEST(LinkForces, ACompressedOrBentChainFeelsNoForce) {
    Particles compressed = straight_chain(7, 0.9 * r0, tilted_axis);
    // A zigzag of links 0.95 r0 long.
    Particles bent(3);
    for (int k = 0; k < 7; ++k) {
        const std::array<Real, 3> x{k * 0.6 * r0, (k % 2) * 0.7 * r0, 0};
        bent.add(Kind::fibre, x, 2065, mortar_mass, 0);
        if (k > 0) {
            bent.links.add(k - 1, k, r0);
        }
    }
    for (const Particles* p : {&compressed, &bent}) {
        const Accelerations acc = link_accelerations(*p);
        for (int d = 0; d < 3; ++d) {
            for (const Real a : acc.values[d]) {
                EXPECT_EQ(a, 0.0);
            }
        }
    }
}

TEST(LinkForces, AddsToTheAccelerationsAlreadyThere) {
    Particles p = straight_chain(2, 1.1 * r0, {1, 0, 0});
    Accelerations acc(2);
    acc.values[0] = {1.0, 2.0};
    acc.values[1] = {3.0, 4.0};
    ecc::add_link_accelerations<3>(p, axial_stiffness(), acc.pointers());
    const Real a = axial_stiffness() * 0.1 / mortar_mass;
    EXPECT_NEAR(acc.values[0][0], 1.0 + a, 1e-12 * a);
    EXPECT_NEAR(acc.values[0][1], 2.0 - a, 1e-12 * a);
    EXPECT_EQ(acc.values[1][0], 3.0);
    EXPECT_EQ(acc.values[1][1], 4.0);
}

TEST(LinkForces, TwoDimensionalLinksPullToo) {
    Particles p(2);
    p.add(Kind::fibre, std::array<Real, 2>{0, 0}, 2065, 0.01, 0);
    p.add(Kind::fibre, std::array<Real, 2>{0, 1.2 * r0}, 2065, 0.01, 0);
    p.links.add(0, 1, r0);
    std::array<AlignedVector<Real>, 2> acc{AlignedVector<Real>(2, 0), AlignedVector<Real>(2, 0)};
    ecc::add_link_accelerations<2>(p, axial_stiffness(), {&acc[0], &acc[1]});
    EXPECT_EQ(acc[0][0], 0.0);
    EXPECT_DOUBLE_EQ(acc[1][0], axial_stiffness() * 0.2 / 0.01);
    EXPECT_DOUBLE_EQ(acc[1][1], -axial_stiffness() * 0.2 / 0.01);
}

// A chain stretched uniformly by 1 % and released, with velocity Verlet and no damping.
// The interior links pull equally both ways, so at first only the ends are pulled, inward,
// and every force stays along the chain's line. An undamped tension-only chain does not come
// to rest: it oscillates, links going slack and being re-stretched (the chain even folds
// over itself along its line), with its energy conserved, so no link ever stretches beyond
// what the initial strain energy allows.
void expect_released_chain_stays_on_its_line(const std::array<Real, 3>& axis,
                                             Real allowed_deviation) {
    constexpr int n = 7;
    constexpr Real strain = 0.01;
    Particles p = straight_chain(n, (1 + strain) * r0, axis);
    const std::array<Real, 3> origin{p.x[0][0], p.x[1][0], p.x[2][0]};

    const Accelerations first = link_accelerations(p);
    const Real end_acceleration = axial_stiffness() * strain / mortar_mass;
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(first.values[d][0], end_acceleration * axis[d], 1e-9 * end_acceleration);
        EXPECT_NEAR(first.values[d][n - 1], -end_acceleration * axis[d], 1e-9 * end_acceleration);
        for (int k = 1; k < n - 1; ++k) {
            EXPECT_NEAR(first.values[d][k], 0.0, 1e-9 * end_acceleration);
        }
    }

    const ecc::FibreLinkTimeStep limit =
        *ecc::fibre_link_time_step(p, ecc::testing::fibre_parameters(3));
    const Real dt = limit.coefficient *
                    std::sqrt(limit.particle_mass * limit.rest_length / limit.axial_stiffness);
    // Strain energy at the start, all links alike; if it all went into one link, that link
    // would be stretched by sqrt(n - 1) times the strain.
    const Real largest_allowed = r0 * (1 + std::sqrt(n - 1.0) * strain * 1.01);
    Accelerations acc = first;
    Real longest = 0;
    bool some_link_slack = false;
    for (int step = 0; step < 5000; ++step) {
        for (std::size_t a = 0; a < p.size(); ++a) {
            for (int d = 0; d < 3; ++d) {
                p.v[d][a] += 0.5 * dt * acc.values[d][a];
                p.x[d][a] += dt * p.v[d][a];
            }
        }
        acc = link_accelerations(p);
        for (std::size_t a = 0; a < p.size(); ++a) {
            for (int d = 0; d < 3; ++d) {
                p.v[d][a] += 0.5 * dt * acc.values[d][a];
            }
        }
        for (const ecc::FibreLink& l : p.links.all()) {
            longest = std::max(longest, link_length(p, l));
            some_link_slack = some_link_slack || link_length(p, l) < r0;
        }
    }
    EXPECT_LE(longest, largest_allowed);
    EXPECT_TRUE(some_link_slack);
    EXPECT_LE(lateral_deviation(p, origin, axis), allowed_deviation);
}

// Along an axis the forces have no other component at all.
TEST(StretchedChain, AlongAnAxisIsPulledTowardItsRestLengthAndStaysExactlyOnTheAxis) {
    expect_released_chain_stays_on_its_line({0, 0, 1}, 0.0);
}

// Along a tilted line the directions carry round-off, and the tiny angular momentum it
// gives the chain turns it faster whenever the chain folds up: after 5000 steps the
// deviation is ~1e-10 of the fibre length (it is 0 in exact arithmetic).
TEST(StretchedChain, AlongATiltedLineIsPulledTowardItsRestLengthAndStaysOnTheLine) {
    expect_released_chain_stays_on_its_line(tilted_axis, 1e-9 * 0.012);
}

// With a drag -gamma v strong enough to overdamp every mode of the linked chain, the links
// creep back to r0 from above and the chain settles straight at its rest length (an
// underdamped tension-only chain would overshoot into slack and stop short of r0).
TEST(StretchedChain, SettlesStraightAtItsRestLengthWhenDamped) {
    constexpr int n = 7;
    Particles p = straight_chain(n, 1.01 * r0, tilted_axis);
    const Real omega = std::sqrt(axial_stiffness() / (r0 * mortar_mass)); // sqrt(k / m)
    const Real gamma = 5 * omega; // above 2 omega_max = 4 omega
    const Real dt = 0.2 / omega;  // the fibre-link step
    Accelerations acc = link_accelerations(p);
    Real shortest = r0;
    for (int step = 0; step < 5000; ++step) {
        for (std::size_t a = 0; a < p.size(); ++a) {
            for (int d = 0; d < 3; ++d) {
                p.v[d][a] += 0.5 * dt * (acc.values[d][a] - gamma * p.v[d][a]);
                p.x[d][a] += dt * p.v[d][a];
            }
        }
        acc = link_accelerations(p);
        for (std::size_t a = 0; a < p.size(); ++a) {
            for (int d = 0; d < 3; ++d) {
                p.v[d][a] = (p.v[d][a] + 0.5 * dt * acc.values[d][a]) / (1 + 0.5 * gamma * dt);
            }
        }
        for (const ecc::FibreLink& l : p.links.all()) {
            shortest = std::min(shortest, link_length(p, l));
        }
    }
    EXPECT_GE(shortest, r0 * (1 - 1e-12));
    for (const ecc::FibreLink& l : p.links.all()) {
        EXPECT_NEAR(link_length(p, l), r0, 1e-8 * r0);
    }
    const ecc::FibreShapeReport report = ecc::fibre_shape_report(p);
    ASSERT_EQ(report.statistics.fibres, 1u);
    EXPECT_NEAR(report.statistics.bending_ratio_mean, 1.0, 1e-8);
    EXPECT_NEAR(report.statistics.end_to_end_ratio_mean, 1.0, 1e-8);
}

// Two particles on one link, stretched and released, integrated with the predictor-
// corrector of model.md section 6: predict to the half step with the rates at the start,
// evaluate, then final = start + dt rate*.
struct LinkOscillation {
    Particles p = straight_chain(2, 1.0 * r0, {1, 0, 0});
    Real dt;
    Real stiffness = axial_stiffness() / r0; // k = EA / r0 [N/m]

    LinkOscillation(Real strain, Real dt_coefficient) {
        p.x[0][1] = p.x[0][0] + (1 + strain) * r0;
        dt = dt_coefficient * std::sqrt(mortar_mass * r0 / axial_stiffness());
    }

    Real length() const { return link_length(p, p.links[0]); }

    Real energy() const {
        Real kinetic = 0;
        for (std::size_t a = 0; a < 2; ++a) {
            for (int d = 0; d < 3; ++d) {
                kinetic += 0.5 * p.mass[a] * p.v[d][a] * p.v[d][a];
            }
        }
        const Real stretch = std::max(length() - r0, Real{0});
        return kinetic + 0.5 * stiffness * stretch * stretch;
    }

    // One step; true if the link was stretched at the start, the half step and the end.
    bool step() {
        Particles start = p;
        const Accelerations rate = link_accelerations(p);
        bool stretched = length() >= r0;
        for (std::size_t a = 0; a < 2; ++a) {
            for (int d = 0; d < 3; ++d) {
                p.x[d][a] += 0.5 * dt * p.v[d][a];
                p.v[d][a] += 0.5 * dt * rate.values[d][a];
            }
        }
        stretched = stretched && length() >= r0;
        const Accelerations half = link_accelerations(p);
        for (std::size_t a = 0; a < 2; ++a) {
            for (int d = 0; d < 3; ++d) {
                const Real v_half = p.v[d][a];
                p.x[d][a] = start.x[d][a] + dt * v_half;
                p.v[d][a] = start.v[d][a] + dt * half.values[d][a];
            }
        }
        return stretched && length() >= r0;
    }

    // The linear period 2 pi / omega of the stretched link, omega^2 = k / (m / 2).
    Real period() const { return 2 * std::numbers::pi / std::sqrt(2 * stiffness / mortar_mass); }
};

// While the link is stretched it is a linear oscillator, and the predictor-corrector (the
// explicit midpoint rule) multiplies its energy by exactly 1 + (omega dt)^4 / 4 each step:
// it is not energy-conserving at any dt. At the fibre-link step (omega dt = 0.2 sqrt 2) that
// is +0.16 % a step, about +1.8 % per stretched half-oscillation of an undamped link.
TEST(LinkOscillation, PredictorCorrectorGainsTheMidpointRuleFactorWhileStretched) {
    LinkOscillation o(0.1, 0.2);
    const Real omega_dt = 2 * std::numbers::pi / o.period() * o.dt;
    EXPECT_NEAR(omega_dt, 0.2 * std::sqrt(2.0), 1e-12);
    const Real factor = 1 + std::pow(omega_dt, 4) / 4;
    int checked = 0;
    for (int step = 0; step < 2000; ++step) {
        const Real before = o.energy();
        if (o.step()) {
            EXPECT_NEAR(o.energy() / before, factor, 1e-9);
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

// Bounded energy over 1000 periods needs (omega dt)^3 well below 1e-3: a tenth of the
// fibre-link step keeps the drift of the undamped link under 1 %.
TEST(LinkOscillation, EnergyStaysBoundedOver1000PeriodsAtATenthOfTheFibreLinkStep) {
    for (const Real strain : {0.01, 0.1}) {
        LinkOscillation o(strain, 0.02);
        const Real initial = o.energy();
        const auto steps = static_cast<long>(1000 * o.period() / o.dt);
        Real largest = initial, smallest = initial;
        for (long step = 0; step < steps; ++step) {
            o.step();
            largest = std::max(largest, o.energy());
            smallest = std::min(smallest, o.energy());
        }
        EXPECT_LT(largest / initial, 1.01) << "strain " << strain;
        EXPECT_GT(smallest / initial, 0.99) << "strain " << strain;
    }
}

TEST(FibreLinkTimeStep, UsesTheLightestLinkedParticleAndTheShortestLink) {
    Particles p = straight_chain(3, r0, {1, 0, 0});
    p.mass[2] = 0.5 * mortar_mass;
    const std::array<Real, 3> loose{0, 0, 0};
    p.add(Kind::mortar, loose, 2065, 1e-6); // not linked: does not count
    const ecc::FibreParameters parameters = ecc::testing::fibre_parameters(3);
    const std::optional<ecc::FibreLinkTimeStep> limit = ecc::fibre_link_time_step(p, parameters);
    ASSERT_TRUE(limit.has_value());
    EXPECT_EQ(limit->particle_mass, 0.5 * mortar_mass);
    EXPECT_EQ(limit->rest_length, r0);
    EXPECT_EQ(limit->axial_stiffness, parameters.axial_stiffness());
    EXPECT_EQ(limit->coefficient, 0.2);

    ecc::TimeStepParameters step{0.006, 0.004, 2065};
    step.fibre_link = limit;
    ecc::TimeStepMaxima maxima;
    maxima.observe_sound_speed(1.0); // acoustic limit 1.2e-3 s, above the link's ~3.2e-4 s
    const ecc::TimeStep dt = ecc::compute_time_step(step, maxima);
    EXPECT_EQ(dt.limited_by, ecc::TimeStepCriterion::fibre_link);
    EXPECT_DOUBLE_EQ(dt.dt, 0.2 * std::sqrt(0.5 * mortar_mass * r0 / parameters.axial_stiffness()));

    EXPECT_FALSE(ecc::fibre_link_time_step(Particles(3), parameters).has_value());
}

} // namespace
