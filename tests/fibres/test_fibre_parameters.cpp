#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "fibre_test_support.hpp"

namespace {

using ecc::FibreMass;
using ecc::Real;
using ecc::testing::fibre_parameters;

TEST(FibreParameters, DefaultsAreTheModelsFibre) {
    const ecc::FibreParameters p = fibre_parameters(3);
    EXPECT_EQ(p.particles_per_fibre, 7);
    EXPECT_EQ(p.length, 0.012);
    EXPECT_EQ(p.diameter, 39e-6);
    EXPECT_EQ(p.modulus, 42.8e9);
    EXPECT_EQ(p.volume_fraction, 0.02);
    EXPECT_EQ(p.count, -1);
    EXPECT_DOUBLE_EQ(p.max_inclination, std::numbers::pi / 2);
    EXPECT_EQ(p.min_distance_over_dx, 0.25);
    EXPECT_EQ(p.mass, FibreMass::own_volume); // the fill holds the test's volume (issue 37)
    EXPECT_EQ(p.link_dt_coefficient, 0.2);
    EXPECT_DOUBLE_EQ(p.rest_length(), 0.002);
    EXPECT_DOUBLE_EQ(p.min_distance(0.004), 0.001);
    // EA = E_f pi d_f^2 / 4 = 51.13 N.
    EXPECT_NEAR(p.axial_stiffness(), 42.8e9 * std::numbers::pi * 39e-6 * 39e-6 / 4, 1e-12);
    EXPECT_NEAR(p.axial_stiffness(), 51.13, 0.01);
}

TEST(FibreParameters, TwoDimensionalInclinationDefaultsTo30Degrees) {
    EXPECT_DOUBLE_EQ(fibre_parameters(2).max_inclination, std::numbers::pi / 6);
}

TEST(FibreParameters, InclinationIsReadInDegrees) {
    EXPECT_DOUBLE_EQ(fibre_parameters(3, {"fibre_max_inclination=45"}).max_inclination,
                     std::numbers::pi / 4);
}

TEST(FibreParameters, CountIsGivenOrRoundedFromTheVolumeFraction) {
    EXPECT_EQ(fibre_parameters(3).fibre_count(15000), 300u);
    EXPECT_EQ(fibre_parameters(3).fibre_count(64'800), 1296u); // the U-box (cases.md)
    EXPECT_EQ(fibre_parameters(3).fibre_count(15'024), 300u);  // 300.48
    EXPECT_EQ(fibre_parameters(3).fibre_count(15'026), 301u);  // 300.52
    EXPECT_EQ(fibre_parameters(2, {"fibre_count=30"}).fibre_count(1200), 30u);
    EXPECT_STREQ(fibre_parameters(2, {"fibre_count=30"}).count_key(), "fibre_count");
    EXPECT_STREQ(fibre_parameters(3).count_key(), "fibre_volume_fraction");
}

TEST(FibreParameters, OwnVolumeIsTheParticlesShareOfTheFibre) {
    const ecc::FibreParameters p = fibre_parameters(3, {"fibre_mass=own_volume"});
    EXPECT_EQ(p.mass, FibreMass::own_volume);
    const Real area = std::numbers::pi * 39e-6 * 39e-6 / 4;
    EXPECT_DOUBLE_EQ(p.fibre_particle_volume(3), area * 0.012 / 7);
    EXPECT_DOUBLE_EQ(p.fibre_particle_volume(2), 39e-6 * 0.012 / 7);
}

TEST(FibreParameters, OutOfRangeValuesAreInputErrors) {
    for (const char* bad :
         {"fibre_particles=1", "fibre_length=0", "fibre_diameter=-1e-6", "fibre_modulus=0",
          "fibre_volume_fraction=0.6", "fibre_count=-2", "fibre_max_inclination=91",
          "fibre_min_distance_over_dx=1.5", "fibre_mass=steel", "fibre_max_tries=0",
          "fibre_link_dt_coefficient=0"}) {
        EXPECT_THROW(fibre_parameters(3, {bad}), ecc::InputError) << bad;
    }
}

} // namespace
