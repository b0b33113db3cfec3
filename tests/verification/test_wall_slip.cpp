// The wall interface law (walls.md section 2, boundary/wall_slip.hpp) on the exact channel
// solutions: a channel between dummy plates driven by g_x, Newtonian, its wall stress
// tau_w = rho g_x H / 2 = 10 Pa at the poiseuille defaults (rho 1000, g_x 1, H 20 mm,
// mu 1 Pa s), eta_i = 200 Pa s/m so that the slip (0.05 m/s at tau_0i = 0) is of the order
// of the parabola's own 0.05 m/s.
//
// Measured (u_s error | profile L2 against the slipping exact profile), 2D:
//   tau_0i = 0 (Navier):   H = 10 / 20 / 40 dx: 1.1 / 0.3 / 0.2 %  | 0.35 / 0.20 / 0.39 %
//   tau_0i = 5 Pa:         1.6 / 0.5 / 0.4 %                      | 0.35 / 0.37 / 0.54 %
//   tau_0i = 50 Pa > tau_w: no slip, u_s -4e-5 m/s, L2 0.8 % against the no-slip parabola
// 3D (periodic in x and y, 10 x 10 dx): Navier 2.4 / 1.0 %, 5 Pa 5.2 / 2.1 % at 10 / 20 dx
// (40 dx and the 3D set are in tests/validation/test_wall_slip_channels.cpp).
// t_end = 1 s: with slip the slowest start-up mode decays ~2 times slower than without (the
// case's default t_end is eight no-slip decay times).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "engine_run_support.hpp"

namespace ecc {
namespace {

struct ChannelRun {
    double slip, slip_exact, profile_error;
};

ChannelRun run_channel(const test::TempDir& dir, const std::string& name, const std::string& more) {
    const auto summary = test::run_case_summary(
        dir,
        "--case poiseuille-2d --set wall_model=dummy --set viscous_form=pair --set t_end=1 "
        "--set wall_slip=interface --set wall_slip_coefficient=200 " +
            more,
        name);
    EXPECT_EQ(summary["status"], "ok");
    const auto& i = summary["indices"];
    return {i["wall_slip_m_s"].get<double>(), i["wall_slip_exact_m_s"].get<double>(),
            i["profile_error_l2"].get<double>()};
}

// u_s and the profile within 3 % of the exact ones at H = 10 and 20 dx, for Navier slip
// (tau_0i = 0) and slip past a yield stress (tau_0i = tau_w / 2); the error smaller at the
// finer spacing.
TEST(WallSlip, ChannelSlipsAsTheInterfaceLawSays) {
    const test::TempDir dir;
    for (const std::string yield : {"0", "5"}) {
        const ChannelRun coarse =
            run_channel(dir, "coarse" + yield, "--set dx=0.002 --set wall_yield_stress=" + yield);
        const ChannelRun fine =
            run_channel(dir, "fine" + yield, "--set wall_yield_stress=" + yield);
        EXPECT_EQ(coarse.slip_exact, yield == "0" ? 0.05 : 0.025);
        for (const ChannelRun& run : {coarse, fine}) {
            EXPECT_NEAR(run.slip, run.slip_exact, 0.03 * run.slip_exact) << "tau_0i " << yield;
            EXPECT_LT(run.profile_error, 0.03) << "tau_0i " << yield;
        }
        EXPECT_LT(std::abs(fine.slip - fine.slip_exact), std::abs(coarse.slip - coarse.slip_exact))
            << "tau_0i " << yield;
    }
}

// tau_0i above the wall stress: the no-slip parabola (within 2 %, as the no-slip walls) and
// a slip below 0.5 % of the parabola's u_max = 0.05 m/s.
TEST(WallSlip, BelowTheInterfaceYieldStressTheWallHolds) {
    const test::TempDir dir;
    const ChannelRun run = run_channel(dir, "held", "--set wall_yield_stress=50");
    EXPECT_EQ(run.slip_exact, 0);
    EXPECT_LT(std::abs(run.slip), 0.005 * 0.05);
    EXPECT_LT(run.profile_error, 0.02);
}

// The implicit viscous step, the dummies' velocities frozen in its system, meets the same 3 %.
TEST(WallSlip, ImplicitViscousStepSlipsTheSame) {
    const test::TempDir dir;
    const ChannelRun run =
        run_channel(dir, "implicit", "--set wall_yield_stress=5 --set viscosity_solver=implicit");
    EXPECT_NEAR(run.slip, run.slip_exact, 0.03 * run.slip_exact);
    EXPECT_LT(run.profile_error, 0.03);
}

// The 3D periodic channel (10 x 10 dx across, H = 20 dx, the implicit step for speed): slip
// past the yield stress within 3 %.
TEST(WallSlip, ThreeDimensionalChannelSlips) {
    const test::TempDir dir;
    const auto summary = test::run_case_summary(
        dir, "--case poiseuille-3d --set wall_model=dummy --set viscous_form=pair "
             "--set viscosity_solver=implicit --set t_end=1 --set wall_slip=interface "
             "--set wall_slip_coefficient=200 --set wall_yield_stress=5 --set channel_length=0.01 "
             "--set channel_width=0.01");
    ASSERT_EQ(summary["status"], "ok");
    const auto& i = summary["indices"];
    EXPECT_NEAR(i["wall_slip_m_s"].get<double>(), 0.025, 0.03 * 0.025);
    EXPECT_LT(i["profile_error_l2"].get<double>(), 0.03);
}

// A workability test with the law on every wall (its defaults, tau_0i = 20 Pa, eta_i =
// 1000 Pa s/m) runs: before the fitted profile was kept for dummies whose fluid spreads
// over enough heights (boundary/wall_slip.hpp), slump-mini-2d stopped at step 20 with a
// particle's density at 23 kg/m^3.
TEST(WallSlip, SlumpRunsWithTheInterfaceLaw) {
    const test::TempDir dir;
    const auto summary = test::run_case_summary(
        dir, "--case slump-mini-2d --set wall_slip=interface --set t_end=0.3");
    ASSERT_EQ(summary["status"], "ok");
    EXPECT_GT(summary["indices"]["spread_m"].get<double>(), 0.1); // the cone's base: 10 cm
}

} // namespace
} // namespace ecc
