// Rheology laws (model.md section 2): asymptotics of the Cross model, the finite rest limit
// of the Papanastasiou regularisation, monotonicity, max_viscosity as a bound, the batch
// path against the scalar path, and the parameter defaults of model.md section 1.
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "physics/batch_evaluation.hpp"
#include "sph/rheology.hpp"

namespace ecc {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

const RheologyParameters defaults{};

// A shear-thinning Herschel-Bulkley fit (n < 1) and a shear-thickening one (n > 1), with the
// default yield stress and regularisation.
const RheologyParameters shear_thinning{.consistency = 60, .flow_index = 0.5};
const RheologyParameters shear_thickening{.consistency = 5, .flow_index = 1.5};

// 0 and a log-spaced grid over 1e-10 .. 1e6 1/s, 40 points a decade: from rest far past
// any shear rate a slump or funnel flow reaches (~1e2 1/s).
std::vector<Real> shear_rate_grid() {
    std::vector<Real> gdot{0};
    for (int i = 0; i <= 16 * 40; ++i) {
        gdot.push_back(std::pow(10.0, -10 + i / 40.0));
    }
    return gdot;
}

struct NamedLaw {
    std::string name;
    Rheology law;
    bool maximum_at_rest; // max_viscosity attained at gdot = 0
};

std::vector<NamedLaw> all_laws() {
    return {
        {"cross", CrossRheology(defaults), true},
        {"bingham_papanastasiou", BinghamPapanastasiouRheology(defaults), true},
        {"herschel_bulkley_n1", HerschelBulkleyRheology(defaults), true},
        {"herschel_bulkley_n0.5", HerschelBulkleyRheology(shear_thinning), true},
        {"herschel_bulkley_n1.5", HerschelBulkleyRheology(shear_thickening), false},
        {"newtonian", NewtonianRheology(defaults), true},
    };
}

// (1 - exp(-x))/x in long double (64-bit mantissa): a reference 2^11 times finer than Real.
Real reference_one_minus_exp_over_x(Real x) {
    const long double xl = x;
    return static_cast<Real>(-std::expm1(-xl) / xl);
}

TEST(RheologyParameters, DefaultsAreTheMaterialOfModelSection1) {
    EXPECT_EQ(defaults.density, 2065);
    EXPECT_EQ(defaults.plastic_viscosity, 17);
    EXPECT_EQ(defaults.yield_stress, 165);
    EXPECT_EQ(defaults.zero_shear_viscosity, 17000);
    // Derived defaults follow a changed plastic viscosity.
    const RheologyParameters thicker{.plastic_viscosity = 20};
    EXPECT_EQ(thicker.zero_shear_viscosity, 20000);
    EXPECT_EQ(thicker.consistency, 20);
}

TEST(RheologyParameters, YieldStressLawsShareTheCrossRestViscosity) {
    // m = (mu_0 - mu_B)/tau_B gives mu_B + tau_B m = mu_0 (to round-off, 4 eps).
    const Real mu_0 = defaults.zero_shear_viscosity;
    EXPECT_NEAR(BinghamPapanastasiouRheology(defaults).mu_eff(0.0), mu_0, 4 * eps * mu_0);
    EXPECT_NEAR(HerschelBulkleyRheology(defaults).mu_eff(0.0), mu_0, 4 * eps * mu_0);
    EXPECT_EQ(CrossRheology(defaults).mu_eff(0.0), mu_0);
}

TEST(CrossRheology, TendsToZeroShearViscosityAtRest) {
    const CrossRheology cross(defaults);
    const Real mu_0 = defaults.zero_shear_viscosity;
    const Real k = mu_0 / defaults.yield_stress; // 103 s
    EXPECT_EQ(cross.mu_eff(0.0), mu_0);
    // mu_0 - mu_eff = mu_0 K gdot (1 - mu_B/mu_0)/(1 + K gdot): the relative departure is
    // O(K gdot), between 0.5 K gdot and K gdot while K gdot <= 0.1 (here 1e-7 .. 1e-1).
    for (Real gdot = 1e-9; gdot <= 1e-3; gdot *= 10) {
        const Real departure = (mu_0 - cross.mu_eff(gdot)) / mu_0;
        EXPECT_LE(departure, k * gdot) << "gdot " << gdot;
        EXPECT_GE(departure, 0.5 * k * gdot) << "gdot " << gdot;
    }
}

TEST(CrossRheology, TendsToTheBinghamLawAtHighShear) {
    const CrossRheology cross(defaults);
    const Real mu_b = defaults.plastic_viscosity;
    const Real tau_b = defaults.yield_stress;
    const Real k = defaults.zero_shear_viscosity / tau_b;
    // mu_cross = (mu_B + tau_B/gdot) K gdot/(1 + K gdot): below the Bingham law by the
    // relative 1/(1 + K gdot) < 1/(K gdot). Checked both as the O(1/(K gdot)) bound and as
    // the identity, to round-off (the division chain: 1e-14 absolute on a ratio near 1).
    for (Real gdot = 1; gdot <= 1e5; gdot *= 10) {
        const Real bingham = mu_b + tau_b / gdot;
        const Real shortfall = 1 - cross.mu_eff(gdot) / bingham;
        EXPECT_GT(shortfall, 0.0) << "gdot " << gdot;
        EXPECT_LE(shortfall, 1 / (k * gdot)) << "gdot " << gdot;
        EXPECT_NEAR(shortfall, 1 / (1 + k * gdot), 1e-14) << "gdot " << gdot;
    }
}

TEST(BinghamPapanastasiouRheology, RestLimitIsFiniteAndContinuous) {
    const BinghamPapanastasiouRheology law(defaults);
    const Real mu_b = defaults.plastic_viscosity;
    const Real tau_b = defaults.yield_stress;
    const Real m = defaults.papanastasiou_exponent;
    EXPECT_EQ(law.mu_eff(0.0), mu_b + tau_b * m); // the series branch at x = 0 is exactly 1

    // Against the long-double reference from x = m gdot = 1e-15 to 1e3, across the switch
    // to the series at x = 1e-5: both branches are good to ~2 ulp of the yield term, so
    // 4 eps relative to mu_eff.
    for (Real x = 1e-15; x <= 1e3; x *= 1.1) {
        const Real gdot = x / m;
        const Real expected = mu_b + tau_b * m * reference_one_minus_exp_over_x(x);
        EXPECT_NEAR(law.mu_eff(gdot), expected, 4 * eps * expected) << "m gdot " << x;
    }
    // Either side of the switch the two branches agree to round-off (4 eps).
    const Real below = law.mu_eff(1e-5 * (1 - 1e-12) / m);
    const Real above = law.mu_eff(1e-5 * (1 + 1e-12) / m);
    EXPECT_NEAR(below, above, 4 * eps * below);
}

TEST(BinghamPapanastasiouRheology, ApproachesTheBinghamLawAtHighShear) {
    const BinghamPapanastasiouRheology law(defaults);
    // exp(-m gdot) < 1e-40 for m gdot > 92: mu_eff = mu_B + tau_B/gdot to round-off.
    for (Real gdot = 1; gdot <= 1e4; gdot *= 10) {
        const Real bingham = defaults.plastic_viscosity + defaults.yield_stress / gdot;
        EXPECT_NEAR(law.mu_eff(gdot), bingham, 4 * eps * bingham) << "gdot " << gdot;
    }
}

TEST(HerschelBulkleyRheology, PowerLawIsCappedAtRestAndExactAboveTheCap) {
    const HerschelBulkleyRheology law(shear_thinning);
    const Real k = shear_thinning.consistency;
    const Real cap = shear_thinning.power_law_cap;
    const Real tau_b = shear_thinning.yield_stress;
    const Real m = shear_thinning.papanastasiou_exponent;
    // gdot_c = (mu_max/K)^(1/(n-1)) = (60/17000)^2 = 1.25e-5 1/s.
    const Real gdot_c = std::pow(cap / k, 1 / (shear_thinning.flow_index - 1));
    EXPECT_NEAR(law.mu_eff(0.0), cap + tau_b * m, 4 * eps * (cap + tau_b * m));
    for (Real gdot = 1e-12; gdot <= 1e4; gdot *= 1.3) {
        const Real power_law = gdot < gdot_c ? cap : k / std::sqrt(gdot);
        const Real expected = power_law + tau_b * m * reference_one_minus_exp_over_x(m * gdot);
        // pow(gdot, -1/2) against 1/sqrt(gdot): a few ulp; 8 eps relative.
        EXPECT_NEAR(law.mu_eff(gdot), expected, 8 * eps * expected) << "gdot " << gdot;
    }
}

TEST(HerschelBulkleyRheology, FlowIndexOneIsBinghamPapanastasiou) {
    const HerschelBulkleyRheology hb(defaults);
    const BinghamPapanastasiouRheology bp(defaults);
    for (const Real gdot : shear_rate_grid()) {
        // K_hb = mu_B, n = 1: the same terms, pow(gdot, 0) = 1 exactly.
        EXPECT_NEAR(hb.mu_eff(gdot), bp.mu_eff(gdot), 4 * eps * bp.mu_eff(gdot));
    }
}

TEST(Rheology, YieldStressLawsDecreaseMonotonically) {
    // Every term is non-increasing in gdot for n <= 1 (Newtonian: constant). Round-off can
    // reverse two neighbours where mu_eff is flat (near rest, where it changes by less than
    // an ulp between grid points): allowed up to 2 ulp.
    const std::vector<Real> gdot = shear_rate_grid();
    for (const NamedLaw& entry : all_laws()) {
        if (entry.name == "herschel_bulkley_n1.5") {
            continue; // shear-thickening: rises again at high shear
        }
        std::visit(
            [&](const auto& law) {
                for (std::size_t i = 1; i < gdot.size(); ++i) {
                    const Real previous = law.mu_eff(gdot[i - 1]);
                    EXPECT_LE(law.mu_eff(gdot[i]), previous * (1 + 2 * eps))
                        << entry.name << " at gdot " << gdot[i];
                }
            },
            entry.law);
    }
}

TEST(Rheology, MaxViscosityBoundsMuEff) {
    const std::vector<Real> gdot = shear_rate_grid();
    for (const NamedLaw& entry : all_laws()) {
        const Real bound = max_viscosity(entry.law);
        std::visit(
            [&](const auto& law) {
                // The bound is evaluated from the same constants: 4 eps for its round-off.
                for (const Real g : gdot) {
                    EXPECT_LE(law.mu_eff(g), bound * (1 + 4 * eps))
                        << entry.name << " at gdot " << g;
                }
                if (entry.maximum_at_rest) {
                    EXPECT_NEAR(law.mu_eff(0.0), bound, 4 * eps * bound) << entry.name;
                }
            },
            entry.law);
    }
}

TEST(Rheology, BatchEqualsScalar) {
    std::vector<Real> gdot = shear_rate_grid();
    gdot.resize(gdot.size() / simd::lanes * simd::lanes);
    for (const NamedLaw& entry : all_laws()) {
        std::visit(
            [&](const auto& law) {
                // Arithmetic is identical; xsimd's expm1 and pow differ from libm's by a few
                // ulp, and pow(gdot, n - 1) = exp((n - 1) log gdot) amplifies that by
                // |(n - 1) log gdot| <= 12 on this grid: 1e-14 relative (45 eps) covers it.
                for (std::size_t i = 0; i < gdot.size(); i += simd::lanes) {
                    const auto batch =
                        test::evaluate_batch([&](auto g) { return law.mu_eff(g); }, i, gdot);
                    for (std::size_t l = 0; l < simd::lanes; ++l) {
                        const Real scalar = law.mu_eff(gdot[i + l]);
                        EXPECT_NEAR(batch[l], scalar, 1e-14 * scalar)
                            << entry.name << " at gdot " << gdot[i + l];
                    }
                }
            },
            entry.law);
    }
}

TEST(Rheology, FactoryBuildsTheChosenModel) {
    EXPECT_TRUE(
        std::holds_alternative<CrossRheology>(make_rheology(RheologyModel::cross, defaults)));
    EXPECT_TRUE(std::holds_alternative<BinghamPapanastasiouRheology>(
        make_rheology(RheologyModel::bingham_papanastasiou, defaults)));
    EXPECT_TRUE(std::holds_alternative<HerschelBulkleyRheology>(
        make_rheology(RheologyModel::herschel_bulkley, defaults)));
    const Rheology newtonian = make_rheology(RheologyModel::newtonian, defaults);
    ASSERT_TRUE(std::holds_alternative<NewtonianRheology>(newtonian));
    EXPECT_EQ(std::get<NewtonianRheology>(newtonian).mu_eff(3.0), 17.0);
    EXPECT_EQ(max_viscosity(newtonian), 17.0);
}

} // namespace
} // namespace ecc
