// Single-side law of bridging.md section 2: P_d, P_p, delta_0, the interface table.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "bridging/material.hpp"
#include "bridging/single_side.hpp"
#include "core/error.hpp"

namespace {

using namespace ecc::bridging;
constexpr double pi = std::numbers::pi;

TEST(InterfaceTable, SelectsTheRowOfTheVolumeFraction) {
    const Interface i = *tabulated_interface(0.005);
    EXPECT_EQ(i.frictional_bond, 1.58e6);
    EXPECT_EQ(i.chemical_bond, 1.13);
    EXPECT_EQ(i.snubbing, 0.20);
    EXPECT_EQ(i.slip_hardening, 0.60);
    EXPECT_EQ(tabulated_interface(0.001)->frictional_bond, 1.91e6);
    EXPECT_EQ(tabulated_interface(0.02)->slip_hardening, 0.58);
    EXPECT_FALSE(tabulated_interface(0.03).has_value());
    EXPECT_THROW(yang2008_material(0.03), ecc::InputError);
}

TEST(SingleSide, EtaAndDelta0MatchTheHandValues) {
    const Material m = yang2008_material(0.02);
    // eta = 0.02 * 22e9 / (0.98 * 20e9) = 0.0224489795918...
    EXPECT_NEAR(m.eta(), 0.022448979591836733, 1e-15);
    // delta_0 = 2 * 1.31e6 * (3e-3)^2 * 1.02244898 / (22e9 * 39e-6) = 2.80994719566e-5 m
    EXPECT_NEAR(full_debonding_slip(m, 3e-3), 2.8099471956614818e-05, 1e-17);
}

// The law as written (bridging.md section 2) is NOT continuous at delta_0: at full debonding
// the chemical bond G_d and the (1 + eta) factor drop out. The pull-out branch starts at
// exactly pi tau_0 L_e d_f, the debonding branch ends at
// pi sqrt( (tau_0 L_e d_f (1 + eta))^2 + G_d E_f d_f^3 (1 + eta) / 2 ).
TEST(SingleSide, ForceAtDelta0OnEachBranchIsTheClosedForm) {
    const Material m = yang2008_material(0.02);
    const double L = 3e-3;
    const double d0 = full_debonding_slip(m, L);
    const double x = m.interface.frictional_bond * L * m.fibre.diameter * (1.0 + m.eta());
    const double y2 = m.interface.chemical_bond * m.fibre.modulus * std::pow(m.fibre.diameter, 3) *
                      (1.0 + m.eta()) / 2.0;
    EXPECT_NEAR(side_force(m, L, d0), pi * std::sqrt(x * x + y2), 1e-14);
    EXPECT_NEAR(side_force(m, L, std::nextafter(d0, 1.0)),
                pi * m.interface.frictional_bond * L * m.fibre.diameter, 1e-12);
    // Hand value: 0.49949140 N (debonding end) vs 0.48151191 N (pull-out start).
    EXPECT_NEAR(side_force(m, L, d0), 0.4994914032903052, 1e-12);
    EXPECT_NEAR(side_force(m, L, std::nextafter(d0, 1.0)), 0.4815119060157076, 1e-12);
}

// Continuity at delta_0 holds where the law's two branches meet in principle: without the
// chemical bond and with eta -> 0 (a rigid matrix). The tolerance covers the one-ulp step
// past delta_0 times the branch slope (~1e4 N/m * 1e-20 m).
TEST(SingleSide, ContinuousAtDelta0WithoutChemicalBondOrEta) {
    Material m = yang2008_material(0.02);
    m.interface.chemical_bond = 0.0;
    m.matrix_modulus = 1e300; // eta ~ 1e-289
    for (const double L : {0.5e-3, 3e-3, 6e-3}) {
        const double d0 = full_debonding_slip(m, L);
        const double left = side_force(m, L, d0);
        const double right = side_force(m, L, std::nextafter(d0, 1.0));
        EXPECT_NEAR(left, right, 1e-12 * left) << "L_e = " << L;
    }
}

TEST(SingleSide, PulloutForceReachesZeroAtEmbeddedLengthPlusDelta0) {
    const Material m = yang2008_material(0.02);
    for (const double L : {0.2e-3, 3e-3, 6e-3}) {
        const double d0 = full_debonding_slip(m, L);
        // P_p(L_e + delta_0) = pi tau_0 * 0 * (...): zero up to rounding of L_e + d0 - d0.
        EXPECT_NEAR(pullout_force(m, L, d0, L + d0), 0.0, 1e-12);
        EXPECT_GT(side_force(m, L, 0.999 * (L + d0)), 0.0);
        EXPECT_EQ(side_force(m, L, 1.001 * (L + d0)), 0.0);
    }
}

TEST(SingleSide, DebondingForceAtZeroSlipIsTheChemicalBond) {
    const Material m = yang2008_material(0.02);
    // P_d(0) = pi sqrt(G_d E_f d_f^3 (1 + eta) / 2) = pi sqrt(1.08 * 6.6715716e-4) = 0.084261 N
    const double expected = pi * std::sqrt(1.08 * 0.0006671571612244898);
    EXPECT_NEAR(debonding_force(m, 0.0), expected, 1e-15);
    EXPECT_NEAR(debonding_force(m, 20e-6), 0.42382457161727394, 1e-12);
}

// The fuller Yang et al. (2008) delta_0 adds sqrt(8 G_d L_e^2 (1+eta)/(E_f d_f)); with it the
// debonding force at delta_0 is exactly pi (tau_0 L_e d_f (1+eta) + sqrt(G_d E_f d_f^3 (1+eta)/2)).
TEST(SingleSide, Yang2008Delta0SwitchAddsTheChemicalTerm) {
    Material m = yang2008_material(0.02);
    const double L = 4e-3;
    const double short_form = full_debonding_slip(m, L);
    m.delta0_form = Delta0Form::yang2008;
    const double full_form = full_debonding_slip(m, L);
    const double extra = std::sqrt(8.0 * m.interface.chemical_bond * L * L * (1.0 + m.eta()) /
                                   (m.fibre.modulus * m.fibre.diameter));
    EXPECT_NEAR(full_form - short_form, extra, 1e-18);
    const double x = m.interface.frictional_bond * L * m.fibre.diameter * (1.0 + m.eta());
    const double y = std::sqrt(m.interface.chemical_bond * m.fibre.modulus *
                               std::pow(m.fibre.diameter, 3) * (1.0 + m.eta()) / 2.0);
    EXPECT_NEAR(debonding_force(m, full_form), pi * (x + y), 1e-12);
}

} // namespace
