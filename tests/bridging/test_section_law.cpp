// Section population (bridging.md section 3): N_rep and sigma_i from crossing angles.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "bridging/material.hpp"
#include "bridging/population.hpp"
#include "bridging/section_law.hpp"

namespace {

using namespace ecc::bridging;
constexpr double deg = std::numbers::pi / 180.0;

TEST(SectionLaw, DefaultFibresPerCrossingIsRealOverSimulatedFibres) {
    const Material m = yang2008_material(0.02);
    // 340 x 50 x 50 mm beam: V_f V / (A_f L_f) = 0.02 * 8.5e-4 / (1.19459e-9 * 0.012)
    // = 1.18592e6 real fibres; over 2000 simulated fibres: 592.96 each.
    const double volume = 0.34 * 0.05 * 0.05;
    const double real = 0.02 * volume / (std::numbers::pi * 0.039e-3 * 0.039e-3 / 4.0 * 12e-3);
    EXPECT_NEAR(fibres_per_crossing(m, volume, 2000), real / 2000.0, 1e-9 * real);
    EXPECT_NEAR(real, 1.1859e6, 1e2);
}

// At table nodes the table is the direct mean over L_s, so the section stress is exactly
// N_rep (m(a1) + m(a2)) / A (to rounding).
TEST(SectionLaw, StressIsTheSumOverCrossingsAtTableNodes) {
    const Material m = yang2008_material(0.02);
    const std::vector<double> openings = uniform_openings(0.4e-3, 201);
    const EmbeddedMeanTable table(m, openings, 5 * deg, 16);
    const std::vector<double> angles{0.0, 30 * deg};
    const double n_rep = 6000.0;
    const double area = 0.05 * 0.05;
    const std::vector<double> stress = section_stress(table, angles, n_rep, area);
    const std::vector<double> m0 = mean_over_embedment(m, 0.0, 16, openings);
    const std::vector<double> m30 = mean_over_embedment(m, 30 * deg, 16, openings);
    for (std::size_t k = 0; k < openings.size(); ++k) {
        EXPECT_NEAR(stress[k], n_rep * (m0[k] + m30[k]) / area, 1e-12 * n_rep / area);
    }
}

// Between nodes the table interpolates linearly in angle; at the default 0.5 deg step the
// peak of one crossing's curve is within 1 % of the direct computation.
TEST(SectionLaw, InterpolatedAngleIsCloseToTheDirectCurve) {
    const Material m = yang2008_material(0.02);
    const std::vector<double> openings = uniform_openings(0.6e-3, 601);
    const EmbeddedMeanTable table(m, openings, 0.5 * deg, 32);
    for (const double alpha : {12.3 * deg, 37.8 * deg, 61.1 * deg}) {
        const std::vector<double> angles{alpha};
        const std::vector<double> stress = section_stress(table, angles, 1.0, 1.0);
        const std::vector<double> direct = mean_over_embedment(m, alpha, 32, openings);
        const Peak a = curve_peak(openings, stress);
        const Peak b = curve_peak(openings, direct);
        EXPECT_NEAR(a.stress, b.stress, 0.01 * b.stress) << alpha / deg;
    }
}

} // namespace
