// Path-following law of one inclined fibre (bridging.md section 2).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "bridging/inclined_fibre.hpp"
#include "bridging/material.hpp"
#include "bridging/population.hpp"

namespace {

using namespace ecc::bridging;
constexpr double deg = std::numbers::pi / 180.0;

// A fibre that cannot break, so the later stages are reached (the law allows it).
Material unbreakable() {
    Material m = yang2008_material(0.02);
    m.fibre.strength = 1e15;
    return m;
}

TEST(InclinedFibre, StageOneSplitsTheOpeningEqually) {
    const Material m = yang2008_material(0.02);
    const double theta = 30 * deg;
    InclinedFibre fibre(m, theta, 3e-3);
    const double end = 2.0 * fibre.short_full_debonding_slip() * std::cos(theta);
    for (int k = 1; k <= 100; ++k) {
        const double delta = 0.99 * end * k / 100.0;
        fibre.advance(delta);
        ASSERT_EQ(fibre.stage(), 1);
        EXPECT_EQ(fibre.state().short_opening, delta / 2.0);
        EXPECT_EQ(fibre.state().long_opening, delta / 2.0);
    }
    fibre.advance(1.01 * end);
    EXPECT_EQ(fibre.stage(), 2);
}

// Force balance: the common tension equals the resistance of every side that slipped in
// the step (|residual| < 1e-9 N, bridging.md) and does not exceed the resistance of a side
// that held. Runs through stages 2 and 3 on an unbreakable fibre.
TEST(InclinedFibre, ForceBalanceHoldsInStagesTwoAndThree) {
    const Material m = unbreakable();
    for (const double theta : {0.0, 25 * deg, 50 * deg}) {
        InclinedFibre fibre(m, theta, 5.5e-3);
        int both_slipping[4] = {0, 0, 0, 0};
        FibreState previous = fibre.state();
        for (int k = 1; k <= 4000 && fibre.state().status == FibreStatus::bridging; ++k) {
            fibre.advance(k * 1e-6);
            const FibreState& s = fibre.state();
            if (s.status != FibreStatus::bridging || fibre.stage() == 1) {
                previous = s;
                continue;
            }
            const double rs = fibre.short_resistance(s.short_opening, s.short_branch);
            const double rl = fibre.long_resistance(s.long_opening, s.long_branch);
            if (previous.short_branch != s.short_branch || previous.long_branch != s.long_branch) {
                previous = s; // a side changed branch inside the step: its share moved before
                continue;     // the event, the balance after it is checked from the next step
            }
            const bool short_moved = s.short_opening > previous.short_opening;
            const bool long_moved = s.long_opening > previous.long_opening;
            if (short_moved) {
                EXPECT_NEAR(s.tension, rs, 1e-9);
            } else {
                EXPECT_LE(s.tension, rs + 1e-9);
            }
            if (long_moved) {
                EXPECT_NEAR(s.tension, rl, 1e-9);
            } else {
                EXPECT_LE(s.tension, rl + 1e-9);
            }
            if (short_moved && long_moved) {
                ++both_slipping[fibre.stage()];
            }
            EXPECT_GE(s.long_opening, previous.long_opening); // never decreases
            EXPECT_GE(s.short_opening, previous.short_opening);
            previous = s;
        }
        EXPECT_GT(both_slipping[2], 10) << "theta " << theta; // the root find was exercised
        EXPECT_GT(both_slipping[3], 10) << "theta " << theta;
    }
}

// Hand calculation, aligned fibre (theta = 0), L_s = 3 mm, L_l = 9 mm, V_f = 2 %:
//   eta = 0.02 * 22 / (0.98 * 20) = 0.0224489796
//   delta_0s = 2 tau_0 L_s^2 (1 + eta) / (E_f d_f) = 2.80994720e-5 m
//   K = E_f d_f^3 (1 + eta) / 2 = 6.67157161e-4 N m
//   stage 1 at delta = 40 um (20 um per side): F = pi sqrt((tau_0 * 20e-6 + G_d) K)
//       = pi sqrt((26.2 + 1.08) * 6.67157161e-4) = 0.423824572 N
//   stage 1 ends at delta = 2 delta_0s = 56.199 um with F = P_d(delta_0s) = 0.499491403 N;
//   then the short side pulls out from pi tau_0 L_s d_f = 0.481511906 N while the long side
//   holds at delta_0s, until pi tau_0 (L_s - s)(d_f + beta s) = 0.499491403 N, i.e.
//   -0.58 s^2 + (0.58 * 3e-3 - 39e-6) s + (3e-3 * 39e-6 - 0.4994914 / (pi 1.31e6)) = 0:
//   s = 2.57059047e-6 m, so the long side resumes at delta = 2 delta_0s + s = 58.7695344 um.
TEST(InclinedFibre, AlignedFibreMatchesTheHandCalculation) {
    const Material m = yang2008_material(0.02);
    InclinedFibre fibre(m, 0.0, 3e-3);
    EXPECT_NEAR(fibre.advance(40e-6), 0.42382457161727394, 1e-12);
    const double end_of_stage_1 = 2.0 * 2.8099471956614818e-05;
    EXPECT_NEAR(fibre.advance(end_of_stage_1), 0.4994914032903052, 1e-9);
    EXPECT_NEAR(fibre.advance(end_of_stage_1 + 1e-15), 0.4815119060157076, 1e-9);
    EXPECT_EQ(fibre.stage(), 2);
    const double resume = 5.876953437882554e-05;
    fibre.advance(resume - 1e-9);
    // The long side has held at delta_0s (to the event tolerance, 1e-18 m).
    EXPECT_NEAR(fibre.state().long_opening, 2.8099471956614818e-05, 1e-16);
    fibre.advance(resume + 1e-7);
    EXPECT_GT(fibre.state().long_opening, 2.8099471956614818e-05 + 1e-9);
    // Rupture: aligned, so at (pi/4) d_f^2 sigma_fu = 1.26626604 N, before the long side
    // would reach its own delta_0 (P_d(delta_0l) = 1.48 N > 1.27 N).
    for (int k = 60; k <= 1000 && fibre.state().status == FibreStatus::bridging; ++k) {
        fibre.advance(k * 1e-6);
    }
    EXPECT_EQ(fibre.state().status, FibreStatus::ruptured);
    EXPECT_NEAR(fibre.rupture_tension(), 1.2662660429191699, 1e-12);
}

// Rupture exactly where the tension reaches (pi d_f^2/4) sigma_fu exp(-f' theta): just
// before the located opening the tension is at the strength (within the event tolerance,
// 1e-18 m times a slope ~1e4 N/m, plus the 1e-12 relative step back), just after it the
// fibre carries nothing.
TEST(InclinedFibre, RupturesExactlyAtTheApparentStrength) {
    const Material m = yang2008_material(0.02);
    for (const double theta : {0.0, 20 * deg, 45 * deg, 70 * deg}) {
        const double strength =
            std::numbers::pi * 0.039e-3 * 0.039e-3 / 4.0 * 1060e6 * std::exp(-0.33 * theta);
        InclinedFibre probe(m, theta, 4e-3);
        EXPECT_NEAR(probe.rupture_tension(), strength, 1e-12);
        for (int k = 1; k <= 3000 && probe.state().status == FibreStatus::bridging; ++k) {
            probe.advance(k * 1e-6);
        }
        ASSERT_EQ(probe.state().status, FibreStatus::ruptured) << "theta " << theta;
        const double at = probe.state().final_opening;
        InclinedFibre before(m, theta, 4e-3);
        before.advance(at * (1.0 - 1e-12));
        EXPECT_NEAR(before.state().tension, strength, 1e-9);
        EXPECT_EQ(before.state().status, FibreStatus::bridging);
        InclinedFibre after(m, theta, 4e-3);
        EXPECT_EQ(after.advance(at * (1.0 + 1e-12)), 0.0);
        EXPECT_EQ(after.state().status, FibreStatus::ruptured);
        EXPECT_EQ(after.advance(2.0 * at), 0.0); // irreversible
    }
}

// A short embedment pulls out: the short side passes its pull-out peak, the long side
// holds from then on and the short side takes all further opening until its slip reaches
// L_s + delta_0s, where the force is 0 and stays 0.
TEST(InclinedFibre, ShortSidePullsOutWhileTheLongSideHolds) {
    const Material m = yang2008_material(0.02);
    const double theta = 10 * deg;
    const double ls = 0.4e-3;
    InclinedFibre fibre(m, theta, ls);
    double held = -1.0;
    double peak = 0.0;
    for (int k = 1; k <= 1000 && fibre.state().status == FibreStatus::bridging; ++k) {
        const double force = fibre.advance(k * 1e-6);
        if (force < peak && fibre.stage() == 2) {
            if (held < 0.0) {
                held = fibre.state().long_opening;
            }
            EXPECT_EQ(fibre.state().long_opening, held);
        }
        peak = std::max(peak, force);
    }
    ASSERT_EQ(fibre.state().status, FibreStatus::pulled_out);
    ASSERT_GT(held, 0.0);
    const double slip = (fibre.state().final_opening - held) / std::cos(theta);
    EXPECT_NEAR(slip, ls + fibre.short_full_debonding_slip(), 1e-15);
    EXPECT_EQ(fibre.advance(2e-3), 0.0);
}

TEST(InclinedFibre, CurveFollowsTheObjectAndRejectsClosingOpenings) {
    const Material m = yang2008_material(0.02);
    const std::vector<double> openings = uniform_openings(0.5e-3, 501);
    const std::vector<double> curve = fibre_force_curve(m, 15 * deg, 2e-3, openings);
    InclinedFibre fibre(m, 15 * deg, 2e-3);
    for (std::size_t k = 0; k < openings.size(); ++k) {
        EXPECT_EQ(curve[k], fibre.advance(openings[k]));
    }
    const std::vector<double> closing{1e-4, 0.5e-4};
    EXPECT_THROW(fibre_force_curve(m, 0.0, 2e-3, closing), std::invalid_argument);
    // Parallel to the crack: nothing bridged.
    EXPECT_EQ(fibre_force_curve(m, std::numbers::pi / 2, 2e-3, openings)[100], 0.0);
}

// Snubbing and the cos theta projection: in stage 1 the bridging force at theta is
// P_d(delta / (2 cos theta)) exp(f theta) cos theta.
TEST(InclinedFibre, InclinationAppliesSnubbingAndProjection) {
    const Material m = yang2008_material(0.02);
    const double theta = 40 * deg;
    InclinedFibre fibre(m, theta, 5e-3);
    const double delta = 10e-6;
    const double slip = delta / 2.0 / std::cos(theta);
    const double pd = std::numbers::pi * std::sqrt((1.31e6 * slip + 1.08) * 0.0006671571612244898);
    EXPECT_NEAR(fibre.advance(delta), pd * std::exp(0.2 * theta) * std::cos(theta), 1e-12);
}

} // namespace
