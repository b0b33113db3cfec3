// Random population (bridging.md section 3): densities, quadrature, orientation ranges.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "bridging/angle_density.hpp"
#include "bridging/material.hpp"
#include "bridging/population.hpp"

namespace {

using namespace ecc::bridging;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// Composite Simpson on n (even) intervals: error ~ h^4 f''''/180, below 1e-12 here.
template <class F>
double simpson(F f, double a, double b, int n) {
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int k = 1; k < n; ++k) {
        sum += (k % 2 == 1 ? 4.0 : 2.0) * f(a + k * h);
    }
    return sum * h / 3.0;
}

TEST(AngleDensity, BothDensitiesIntegrateToOneOverTheirRange) {
    for (const AngleDensity density : {AngleDensity::uniform, AngleDensity::sine}) {
        for (const AngleRange range :
             {AngleRange{0.0, pi / 2}, AngleRange{0.0, 30 * deg}, AngleRange{30 * deg, pi / 2},
              AngleRange{10 * deg, 50 * deg}}) {
            const double integral =
                simpson([&](double t) { return angle_density(density, range, t); }, range.min,
                        range.max, 2000);
            EXPECT_NEAR(integral, 1.0, 1e-10);
            EXPECT_NEAR(angle_probability(density, range, range.min, range.max), 1.0, 1e-15);
            EXPECT_EQ(angle_density(density, range, range.max + 1e-3), 0.0);
        }
    }
}

// Mean of cos theta: 2/pi for the uniform (2D-random) density on 0-90 deg, 1/2 for the sine
// (3D-random) density. The midpoint rule with exact cell weights is second order: with
// 1 deg cells the error is ~ h^2/24 ~ 1.3e-5, hence 1e-4.
TEST(AngleDensity, OrientationFactorsOfTheRandomDensities) {
    const AngleRange full{};
    const int cells = 90;
    const double h = (full.max - full.min) / cells;
    double uniform = 0.0;
    double sine = 0.0;
    for (int k = 0; k < cells; ++k) {
        const double lo = k * h;
        uniform +=
            angle_probability(AngleDensity::uniform, full, lo, lo + h) * std::cos(lo + h / 2);
        sine += angle_probability(AngleDensity::sine, full, lo, lo + h) * std::cos(lo + h / 2);
    }
    EXPECT_NEAR(uniform, 2.0 / pi, 1e-4);
    EXPECT_NEAR(sine, 0.5, 1e-4);
}

// bridging.md section 3: halving the quadrature step must move the peak by < 0.5 %.
TEST(Population, HalvingTheQuadratureStepMovesThePeakLessThanHalfAPercent) {
    const Material m = yang2008_material(0.02);
    const std::vector<double> openings = default_openings();
    for (const AngleDensity density : {AngleDensity::uniform, AngleDensity::sine}) {
        const Quadrature base;
        const Quadrature fine{2 * base.angle_cells, 2 * base.embedment_cells};
        const double p1 = random_population_law(m, density, {}, base, openings).peak_stress;
        const double p2 = random_population_law(m, density, {}, fine, openings).peak_stress;
        EXPECT_LT(std::abs(p1 - p2) / p2, 0.005);
        EXPECT_GT(p2, 0.0);
    }
}

// A range restricts theta: with 1 deg cells the 0-90 population is, node for node, the
// 0-30 and 30-90 populations weighted by their probability (1/3, 2/3) - equal to rounding.
TEST(Population, OrientationRangeRestrictsTheAngles) {
    const Material m = yang2008_material(0.02);
    const std::vector<double> openings = uniform_openings(0.6e-3, 301);
    const Quadrature q{90, 16};
    const BridgingCurve all =
        random_population_law(m, AngleDensity::uniform, {0, pi / 2}, q, openings);
    const BridgingCurve low =
        random_population_law(m, AngleDensity::uniform, {0, 30 * deg}, {30, 16}, openings);
    const BridgingCurve high =
        random_population_law(m, AngleDensity::uniform, {30 * deg, pi / 2}, {60, 16}, openings);
    for (std::size_t k = 0; k < openings.size(); ++k) {
        EXPECT_NEAR(all.stress[k], low.stress[k] / 3.0 + 2.0 * high.stress[k] / 3.0,
                    1e-12 * all.peak_stress);
    }
    // A narrow range is the fixed-angle population: (V_f/A_f) * mean over L_s at 40 deg.
    // A 0.02 deg spread moves the curve by far less than the 0.1 % allowed.
    const BridgingCurve narrow =
        random_population_law(m, AngleDensity::sine, {39.99 * deg, 40.01 * deg}, {1, 16}, openings);
    const std::vector<double> mean = mean_over_embedment(m, 40 * deg, 16, openings);
    const double scale = m.volume_fraction / m.fibre.area();
    for (std::size_t k = 0; k < openings.size(); k += 10) {
        EXPECT_NEAR(narrow.stress[k], scale * mean[k], 1e-3 * narrow.peak_stress);
    }
}

// At vanishing opening every fibre is debonding (or, if its embedment is so short that
// delta_0 ~ 0, pulling out from pi tau_0 L_s d_f); the law starts from the chemical bond.
// A hand bound: sigma(0) <= (V_f/A_f) * max over theta of P_d(0) exp(f theta) cos theta.
TEST(Population, StressIsBoundedByTheChemicalBondAtZeroOpening) {
    const Material m = yang2008_material(0.02);
    const std::vector<double> openings{0.0, 1e-9};
    const BridgingCurve c = random_population_law(m, AngleDensity::uniform, {}, {}, openings);
    const double pd0 = pi * std::sqrt(1.08 * 0.0006671571612244898);
    double bound = 0.0;
    for (double t = 0.0; t < pi / 2; t += 1e-3) {
        bound = std::max(bound, pd0 * std::exp(0.2 * t) * std::cos(t));
    }
    EXPECT_GT(c.stress[0], 0.0);
    EXPECT_LE(c.stress[0], m.volume_fraction / m.fibre.area() * bound);
}

} // namespace
