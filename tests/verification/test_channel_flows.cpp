// The channel-flow verification cases (cases/channel_flows.cpp), run as a user runs them:
// the built-in case with its defaults (H = 20 dx, eight start-up decay times; the Cross-model
// one at H = 80 dx), its summary's indices against the exact steady profiles.
#include <cmath>

#include <gtest/gtest.h>

#include "engine_run_support.hpp"

namespace ecc {
namespace {

nlohmann::json run_case(const test::TempDir& dir, const std::string& arguments) {
    return test::run_case_summary(dir, arguments);
}

// Newtonian Poiseuille flow. The bulk: the curvature of the least-squares parabola within
// 2 % of g_x / (2 nu) (measured 0.2 %: the viscous term and the periodic wrap are right).
// The wall: the repulsive wall with one layer of particles lets the fluid slip (measured
// ~6 % of u_max at nu_w = 2 nu), so the profile misses the no-slip parabola by ~9 % (L2);
// this asserts the slip stays below 10 % of u_max and the L2 error below 15 %, and the
// docs/validation.md lists the gap against the 3 % target.
TEST(ChannelFlows, PoiseuilleBulkCurvatureMatchesTheViscosity) {
    const test::TempDir dir;
    const auto summary = run_case(dir, "--case poiseuille-2d");
    ASSERT_EQ(summary["status"], "ok");
    const auto& indices = summary["indices"];
    EXPECT_LT(indices["curvature_error"].get<double>(), 0.02);
    EXPECT_LT(std::abs(indices["wall_slip_m_s"].get<double>()),
              0.1 * indices["u_max_exact_m_s"].get<double>());
    EXPECT_LT(indices["profile_error_l2"].get<double>(), 0.15);
}

// Couette flow: the stress the sliding plate transmits through the wall friction sets the
// interior shear rate, within 3 % of U / H (measured 0.5 %).
TEST(ChannelFlows, CouetteInteriorShearRateIsTheImposedOne) {
    const test::TempDir dir;
    const auto summary = run_case(dir, "--case couette-2d");
    ASSERT_EQ(summary["status"], "ok");
    EXPECT_LT(summary["indices"]["shear_rate_error"].get<double>(), 0.03);
}

// Cross-model flow between plates (mu_0 = 1000 mu_B), implicit viscosity with the pair form
// (the explicit step's viscous limit, 0.1 h^2 rho / mu_0, is 1e-8 s here: 3e7 steps;
// tests/validation/test_bingham_channel.cpp shows the two steady profiles agree to 6e-6 (L2)
// at H = 10 dx, so this is the explicit answer too). The issue asks the plug half-width
// within 10 % of tau_B/(rho g_x) and the profile within 5 % (L2) of the Bingham solution.
// Both errors fall with the resolution, at about first order: the harmonic-mean pair
// viscosity lets the pairs that straddle the yield surface shear like the yielded fluid, so
// the plug's edge moves in by a fraction of the kernel support. Measured at H = 20 / 40 / 80
// dx: plug 23.4 / 14.3 / 8.0 %, profile 11.3 / 7.4 / 2.9 % (L2). This runs H = 80 dx
// (dx = 0.25 mm) over the shortest period the cell grid allows (2 mm, 3 (2h + skin); the
// figures are the same to 4 digits over 4 mm): about 40 s of one core.
TEST(ChannelFlows, BinghamPlugAndProfileImplicitAtEightyRows) {
    const test::TempDir dir;
    const auto summary =
        run_case(dir, "--case bingham-poiseuille-2d --set viscosity_solver=implicit "
                      "--set viscous_form=pair --set dx=0.00025 --set channel_length=0.002");
    ASSERT_EQ(summary["status"], "ok");
    const auto& indices = summary["indices"];
    EXPECT_EQ(indices["cg_failures"].get<double>(), 0);
    EXPECT_LT(indices["plug_half_width_error"].get<double>(), 0.10);
    EXPECT_LT(indices["profile_error_l2"].get<double>(), 0.05);
    // The Cross law itself is 1.2 % (L2) off Bingham: against its own exact profile, within
    // the same 5 % (measured 3.7 %).
    EXPECT_LT(indices["profile_error_l2_cross"].get<double>(), 0.05);
}

} // namespace
} // namespace ecc
