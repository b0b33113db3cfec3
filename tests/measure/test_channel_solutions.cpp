// The references of the bingham-poiseuille-2d case: the Cross law's exact channel profile
// (measure/cross_channel_solution.hpp) and the plug half-width measured on a row profile
// (measure/channel_profile.hpp), checked against what follows from their definitions.
#include <cmath>

#include <gtest/gtest.h>

#include "measure/channel_profile.hpp"
#include "measure/cross_channel_solution.hpp"
#include "sph/rheology.hpp"

namespace ecc {
namespace {

// The case's defaults: rho 1000, mu_B 1, tau_B 5, mu_0 = 1000 mu_B, g_x 1, H 0.02.
CrossChannel case_channel(Real mu0_over_mub = 1000) {
    return {.density = 1000,
            .plastic_viscosity = 1,
            .yield_stress = 5,
            .zero_shear_viscosity = mu0_over_mub,
            .acceleration = 1,
            .height = 0.02};
}

Real bingham_velocity(const CrossChannel& c, Real z) {
    const Real half = c.height / 2, y0 = c.yield_stress / (c.density * c.acceleration);
    const Real y = std::max(std::abs(z - half), y0);
    return c.density * c.acceleration / (2 * c.plastic_viscosity) * (half * half - y * y) -
           c.yield_stress / c.plastic_viscosity * (half - y);
}

// The row profile of the Cross law's exact solution at z_j = (j + 1/2) H / rows.
ChannelProfile exact_rows(const CrossChannel& c, int rows) {
    ChannelProfile p;
    for (int j = 0; j < rows; ++j) {
        const Real z = (j + 0.5) * c.height / rows;
        p.z.push_back(z);
        p.u.push_back(cross_channel_velocity(c, z));
        p.shear_rate.push_back(0);
    }
    return p;
}

TEST(CrossChannelSolution, ShearRateInvertsTheCrossLaw) {
    const CrossChannel c = case_channel();
    const CrossRheology law(RheologyParameters{.density = c.density,
                                               .plastic_viscosity = c.plastic_viscosity,
                                               .yield_stress = c.yield_stress,
                                               .zero_shear_viscosity = c.zero_shear_viscosity});
    for (const Real tau : {1e-3, 0.5, 4.0, 4.99, 5.0, 5.01, 6.0, 10.0, 1e3}) {
        const Real gdot = cross_shear_rate(c, tau);
        EXPECT_NEAR(law.mu_eff(gdot) * gdot, tau, 1e-12 * tau) << tau;
    }
    // The yield rate tau_B / sqrt(mu_0 mu_B) is where the Cross stress equals tau_B.
    EXPECT_NEAR(cross_shear_rate(c, c.yield_stress),
                c.yield_stress / std::sqrt(c.zero_shear_viscosity * c.plastic_viscosity), 1e-15);
}

// No slip at the plates, and as mu_0 / mu_B grows the Cross profile tends to Bingham's: the
// regularisation lets the plug and the yield zone creep, a velocity excess of order
// mu_B / mu_0 (1.6 % of the centre speed at mu_0 = 1000 mu_B).
TEST(CrossChannelSolution, TendsToTheBinghamProfile) {
    const CrossChannel c = case_channel();
    EXPECT_EQ(cross_channel_velocity(c, 0), 0);
    EXPECT_EQ(cross_channel_velocity(c, c.height), 0);
    const Real bingham_centre = bingham_velocity(c, c.height / 2);
    EXPECT_NEAR(cross_channel_velocity(c, c.height / 2), bingham_centre, 0.02 * bingham_centre);
    const CrossChannel stiff = case_channel(1e6);
    for (const Real z : {0.001, 0.004, 0.0075, 0.01}) {
        EXPECT_NEAR(cross_channel_velocity(stiff, z), bingham_velocity(stiff, z),
                    1e-4 * bingham_centre)
            << z;
    }
}

// On the exact Cross profile the row measure finds the plug edge where the Cross stress is
// tau_B, y0 = tau_B / (rho g_x): within 3 % at H = 20 rows (measured 2.5 %) and 1 % at 40
// rows (0.7 %), well inside the 10 % the case is to be held to.
TEST(PlugHalfWidth, FindsTheYieldSurfaceOfTheExactProfile) {
    const CrossChannel c = case_channel();
    const Real y0 = c.yield_stress / (c.density * c.acceleration);
    const Real yield_rate = cross_shear_rate(c, c.yield_stress);
    const auto coarse = plug_half_width(exact_rows(c, 20), c.height, yield_rate);
    const auto fine = plug_half_width(exact_rows(c, 40), c.height, yield_rate);
    ASSERT_TRUE(coarse && fine);
    EXPECT_NEAR(*coarse, y0, 0.03 * y0);
    EXPECT_NEAR(*fine, y0, 0.01 * y0);
    // A Newtonian parabola's shear rate falls below any yield rate only at the centre: no plug.
    ChannelProfile parabola;
    for (int j = 0; j < 20; ++j) {
        const Real z = (j + 0.5) * 0.001;
        parabola.z.push_back(z);
        parabola.u.push_back(z * (c.height - z));
        parabola.shear_rate.push_back(0);
    }
    EXPECT_LT(plug_half_width(parabola, c.height, 1e-6).value_or(0), 1e-12);
}

} // namespace
} // namespace ecc
