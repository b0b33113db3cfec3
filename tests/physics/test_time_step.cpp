// Adaptive time step (model.md section 6): a hand-computed case, each criterion limiting and
// reported as such, the guards, and the order-independence of the maxima.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "time/time_step.hpp"

namespace ecc {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();
constexpr Real h = 0.0026; // 2D: 1.3 dx
constexpr Real dx = 0.002;
constexpr Real rho0 = 2065;

// A PVA fibre link in a 3D case (model.md sections 1, 5): m = rho0 (4 mm)^3 = 1.3216e-4 kg,
// r0_f = 2 mm, EA = 42.8 GPa * pi (39 um)^2 / 4 = 51.128 N.
FibreLinkTimeStep pva_link() {
    return {.particle_mass = rho0 * 0.004 * 0.004 * 0.004,
            .rest_length = 0.002,
            .axial_stiffness = 42.8e9 * std::numbers::pi * 39e-6 * 39e-6 / 4};
}

TimeStepParameters parameters(bool viscous_limit, bool fibres) {
    TimeStepParameters p{.smoothing_length = h, .particle_spacing = dx, .density = rho0};
    p.viscous_limit = viscous_limit;
    if (fibres) {
        p.fibre_link = pva_link();
    }
    return p;
}

TimeStepMaxima maxima(Real acceleration, Real sound_speed, Real pair_rate, Real viscosity) {
    TimeStepMaxima m;
    m.observe_acceleration(acceleration);
    m.observe_sound_speed(sound_speed);
    m.observe_pair_rate(pair_rate);
    m.observe_viscosity(viscosity);
    return m;
}

// The candidates of the hand-computed state below (mpmath, 25 digits):
//   acceleration 0.2 sqrt(0.0026/20)                  = 2.280350850198276e-3 s
//   acoustic     0.2 * 0.0026/(17.155 + 0.0026 * 50)   = 3.008388776395719e-5 s
//   viscous      0.1 * 2065 * 0.002^2 / 17000          = 4.858823529411765e-8 s
//   fibre link   0.2 sqrt(1.3216e-4 * 0.002 / 51.128) = 1.438015529956351e-5 s
// Each is a handful of roundings from its exact value: 8 eps relative.
constexpr Real dt_acceleration = 2.280350850198276e-3;
constexpr Real dt_acoustic = 3.008388776395719e-5;
constexpr Real dt_viscous = 4.858823529411765e-8;
constexpr Real dt_fibre = 1.438015529956351e-5;

TEST(TimeStep, HandComputedCaseIsViscousLimited) {
    // A resting Cross-model mortar (mu_eff = mu_0 = 17000 Pa s) under gravity and pressure:
    // the viscous limit is the ~2e-7 s (here 4.9e-8 s at dx = 2 mm) of model.md section 6.
    const TimeStep step = compute_time_step(parameters(true, true), maxima(20, 17.155, 50, 17000));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::viscous);
    EXPECT_NEAR(step.dt, dt_viscous, 8 * eps * dt_viscous);
}

TEST(TimeStep, EachCriterionCanLimit) {
    // Acoustic: the same state without the viscous limit (implicit viscosity) or fibres.
    TimeStep step = compute_time_step(parameters(false, false), maxima(20, 17.155, 50, 17000));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::acoustic);
    EXPECT_NEAR(step.dt, dt_acoustic, 8 * eps * dt_acoustic);

    // Fibre link: with fibres the link's 1.4e-5 s undercuts the acoustic 3.0e-5 s.
    step = compute_time_step(parameters(false, true), maxima(20, 17.155, 50, 17000));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::fibre_link);
    EXPECT_NEAR(step.dt, dt_fibre, 8 * eps * dt_fibre);

    // Acceleration: an impact, |a| = 1e6 m/s^2, gives 0.2 sqrt(0.0026/1e6) = 1.0198e-5 s.
    step = compute_time_step(parameters(false, false), maxima(1e6, 17.155, 50, 17000));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::acceleration);
    EXPECT_NEAR(step.dt, 1.019803902718557e-5, 8 * eps * 1.02e-5);

    // And the acceleration candidate of the hand-computed state, alone.
    step = compute_time_step(parameters(false, false), maxima(20, 0, 0, 0));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::acceleration);
    EXPECT_NEAR(step.dt, dt_acceleration, 8 * eps * dt_acceleration);
}

// The implicit incompressible pressure's rule (time/time_step.hpp): no acoustic candidate;
// its acceleration coefficient, velocity CFL, dt_max and moving-part limit each limit in
// turn, at the hand-computed values (a few roundings: 8 eps).
TEST(TimeStep, TheImplicitPressuresRuleTakesItsOwnCoefficients) {
    TimeStepParameters p = parameters(false, false);
    p.incompressible = TimeStepParameters::Incompressible{};
    p.incompressible->acceleration_cfl = 0.06;
    TimeStepMaxima m = maxima(9.81, 17.155, 50, 17000); // the acoustic 3.0e-5 s is not a candidate
    m.observe_speed(0.01);

    // 0.06 sqrt(0.0026 / 9.81) = 9.768028e-4 s, below 0.4 * 0.0026 / 0.01 = 0.104 s.
    TimeStep step = compute_time_step(p, m);
    EXPECT_EQ(step.limited_by, TimeStepCriterion::acceleration);
    const Real dt_a = 0.06 * std::sqrt(h / 9.81);
    EXPECT_NEAR(step.dt, dt_a, 8 * eps * dt_a);

    // Twice the coefficient, twice the step.
    p.incompressible->acceleration_cfl = 0.12;
    EXPECT_NEAR(compute_time_step(p, m).dt, 2 * dt_a, 16 * eps * dt_a);

    // 0.4 h / max|v| at 2 m/s: 5.2e-4 s.
    m.observe_speed(2);
    step = compute_time_step(p, m);
    EXPECT_EQ(step.limited_by, TimeStepCriterion::velocity);
    EXPECT_NEAR(step.dt, 0.4 * h / 2, 8 * eps * 5.2e-4);

    // dt_max below both; then a part moving at 10 m/s: dx / 10 per step, 2e-5 s.
    TimeStepMaxima slow = maxima(9.81, 0, 0, 0);
    p.incompressible->dt_max = 1e-4;
    step = compute_time_step(p, slow);
    EXPECT_EQ(step.limited_by, TimeStepCriterion::dt_max);
    EXPECT_EQ(step.dt, 1e-4);
    p.incompressible->part_speed = 10;
    step = compute_time_step(p, slow);
    EXPECT_EQ(step.limited_by, TimeStepCriterion::moving_part);
    EXPECT_NEAR(step.dt, 0.1 * dx / 10, 8 * eps * 2e-5);
}

TEST(TimeStep, CriteriaScaleAsTheirFormulas) {
    // Quadrupling max|a| halves the acceleration dt; doubling mu_eff halves the viscous dt
    // (each a ratio of two computed values: 8 eps).
    const TimeStepParameters p = parameters(true, false);
    const Real a1 = compute_time_step(p, maxima(20, 0, 0, 0)).dt;
    const Real a4 = compute_time_step(p, maxima(80, 0, 0, 0)).dt;
    EXPECT_NEAR(a1 / a4, 2, 8 * eps);
    const Real v1 = compute_time_step(p, maxima(0, 0, 0, 17000)).dt;
    const Real v2 = compute_time_step(p, maxima(0, 0, 0, 34000)).dt;
    EXPECT_NEAR(v1 / v2, 2, 8 * eps);
}

TEST(TimeStep, ZeroMaximaSetNoLimit) {
    const TimeStepParameters p = parameters(true, false);
    // At rest with no flow: no acceleration, no separating pair, no viscosity (Newtonian
    // fluid not yet evaluated): only the sound speed limits, 0.2 h / c.
    TimeStep step = compute_time_step(p, maxima(0, 17.155, 0, 0));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::acoustic);
    EXPECT_NEAR(step.dt, 0.2 * h / 17.155, 4 * eps * step.dt);
    // No sound speed but a separating pair: h/(h rate), still finite.
    step = compute_time_step(p, maxima(0, 0, 50, 0));
    EXPECT_EQ(step.limited_by, TimeStepCriterion::acoustic);
    EXPECT_NEAR(step.dt, 0.2 / 50, 4 * eps * step.dt);
    // Nothing at all: no criterion bounds dt.
    EXPECT_THROW(compute_time_step(p, TimeStepMaxima{}), std::domain_error);
    // A link without stiffness sets no limit either.
    TimeStepParameters slack = p;
    slack.fibre_link =
        FibreLinkTimeStep{.particle_mass = 1e-4, .rest_length = 0.002, .axial_stiffness = 0};
    EXPECT_THROW(compute_time_step(slack, TimeStepMaxima{}), std::domain_error);
}

TEST(TimeStep, ApproachingPairsDoNotRaiseTheAcousticStep) {
    // Only approaching pairs (negative rate): the AV term stays 0, dt = 0.2 h / c_max, not
    // h/(c_max - h |rate|).
    TimeStepMaxima m = maxima(0, 17.155, -500, 0);
    EXPECT_EQ(m.pair_rate(), 0.0);
    EXPECT_NEAR(compute_time_step(parameters(false, false), m).dt, 0.2 * h / 17.155,
                4 * eps * 0.2 * h / 17.155);
}

TEST(TimeStep, MaximaDoNotDependOnOrderOrBlocking) {
    // Exact maxima: observing in any order and merging blocks in any grouping gives
    // bit-identical maxima, hence the same dt on any number of threads.
    std::mt19937_64 random(3);
    std::lognormal_distribution<Real> value(0, 2);
    std::vector<Real> a(10000), c(10000), rate(10000), mu(10000);
    for (std::size_t i = 0; i < a.size(); ++i) {
        a[i] = value(random);
        c[i] = value(random);
        rate[i] = value(random) - 3;
        mu[i] = value(random);
    }
    TimeStepMaxima sequential;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sequential.observe_acceleration(a[i]);
        sequential.observe_sound_speed(c[i]);
        sequential.observe_pair_rate(rate[i]);
        sequential.observe_viscosity(mu[i]);
    }
    TimeStepMaxima blocked;
    for (std::size_t begin = a.size(); begin > 0;) { // reverse order, blocks of 777
        const std::size_t first = begin > 777 ? begin - 777 : 0;
        TimeStepMaxima block;
        for (std::size_t i = first; i < begin; ++i) {
            block.observe_acceleration(a[i]);
            block.observe_sound_speed(c[i]);
            block.observe_pair_rate(rate[i]);
            block.observe_viscosity(mu[i]);
        }
        blocked.merge(block);
        begin = first;
    }
    EXPECT_EQ(blocked.acceleration(), *std::max_element(a.begin(), a.end()));
    EXPECT_EQ(blocked.acceleration(), sequential.acceleration());
    EXPECT_EQ(blocked.sound_speed(), sequential.sound_speed());
    EXPECT_EQ(blocked.pair_rate(), sequential.pair_rate());
    EXPECT_EQ(blocked.viscosity(), sequential.viscosity());
}

TEST(TimeStep, NanMaximaGiveANanStep) {
    // An unstable state (a NaN acceleration) must not be skipped by the max: it survives
    // observation and merging in any order and makes dt NaN for the caller's check.
    TimeStepMaxima block;
    block.observe_acceleration(std::numeric_limits<Real>::quiet_NaN());
    block.observe_acceleration(5);
    TimeStepMaxima total = maxima(3, 17.155, 0, 17000);
    total.merge(block);
    EXPECT_TRUE(std::isnan(total.acceleration()));
    EXPECT_TRUE(std::isnan(compute_time_step(parameters(true, false), total).dt));
}

TEST(TimeStep, NextStepIsTheSmallerOfTheTwoEvaluations) {
    const TimeStep predictor{3e-5, TimeStepCriterion::acoustic};
    const TimeStep corrector{2e-5, TimeStepCriterion::acceleration};
    EXPECT_EQ(smaller_time_step(predictor, corrector).limited_by, TimeStepCriterion::acceleration);
    EXPECT_EQ(smaller_time_step(corrector, predictor).dt, 2e-5);
}

TEST(TimeStep, CriteriaHaveNames) {
    EXPECT_EQ(to_string(TimeStepCriterion::acceleration), "acceleration");
    EXPECT_EQ(to_string(TimeStepCriterion::acoustic), "acoustic");
    EXPECT_EQ(to_string(TimeStepCriterion::viscous), "viscous");
    EXPECT_EQ(to_string(TimeStepCriterion::fibre_link), "fibre_link");
}

} // namespace
} // namespace ecc
