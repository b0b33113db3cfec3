// The workability measures (engine/measure/) on constructed particle sets, whose answers
// follow from the construction.
#include <span>

#include <gtest/gtest.h>

#include "measure/chamber_fill.hpp"
#include "measure/discharge.hpp"
#include "measure/first_time.hpp"
#include "measure/flow_stop.hpp"
#include "measure/spread.hpp"

namespace ecc {
namespace {

constexpr Real dx = 0.002;
constexpr Real support = 2 * 1.3 * dx; // 2h at the cases' h = 1.3 dx

ParticleIndex add(Particles& p, Kind kind, std::array<Real, 3> x, Real rho = 2000,
                  Real mass = 0.016, std::int32_t fibre = no_fibre) {
    return p.add(kind, std::span<const Real>(x.data(), p.dimension()), rho, mass, fibre);
}

TEST(Spread, TwoDIsTheExtentOnThePlatePlusASpacing) {
    Particles p(2);
    for (int i = 0; i <= 100; ++i) { // a bottom row from -0.1 to 0.1 at dx / 2
        add(p, Kind::mortar, {-0.1 + i * dx, 0.5 * dx, 0});
    }
    add(p, Kind::mortar, {0.3, 2.7 * dx, 0});  // beyond the support 2h = 2.6 dx: not on the plate
    add(p, Kind::fibre, {-0.15, 1.5 * dx, 0}); // a fibre particle on the plate counts
    add(p, Kind::mortar, {0.12, 2.5 * dx, 0}); // a heap's thin edge, within the support
    EXPECT_NEAR(spread_diameter<2>(p, 0, support, dx), 0.12 + 0.15 + dx, 1e-12);
    EXPECT_EQ(spread_diameter<2>(Particles(2), 0, support, dx), 0);
}

TEST(Spread, ThreeDIsTheMeanOfTwoPerpendicularExtents) {
    Particles p(3);
    add(p, Kind::mortar, {-0.2, 0, 0.001});
    add(p, Kind::mortar, {0.1, 0.02, 0.001});
    add(p, Kind::mortar, {0, -0.05, 0.003});
    add(p, Kind::mortar, {5, 5, 0.5}); // not on the plate
    // x extent 0.3 + dx, y extent 0.07 + dx.
    EXPECT_NEAR(spread_diameter<3>(p, 0, support, dx), 0.5 * (0.3 + 0.07) + dx, 1e-12);
}

TEST(Spread, DeformabilityIndex) {
    EXPECT_DOUBLE_EQ(deformability_index(0.3, 0.2), 1.25);
    EXPECT_DOUBLE_EQ(deformability_index(0.2, 0.2), 0);
}

TEST(FirstTime, KeepsTheFirstCrossing) {
    FirstTime up(0.5, Reaching::at_least);
    FirstTime down(0.005, Reaching::below);
    const Real values[] = {0.1, 0.4, 0.5, 0.2, 0.6};
    const Real above[] = {1, 0.5, 0.005, 0.004, 0};
    for (int k = 0; k < 5; ++k) {
        up.observe(0.1 * k, values[k]);
        down.observe(0.1 * k, above[k]);
    }
    EXPECT_TRUE(up.reached());
    EXPECT_DOUBLE_EQ(up.time(), 0.2);
    EXPECT_DOUBLE_EQ(down.time(), 0.30000000000000004); // 0.1 * 3, strictly below
    EXPECT_FALSE(FirstTime(1, Reaching::at_least).reached());
}

TEST(FlowStop, StopsAfterTheQuietSpellAndReportsItsStart) {
    FlowStopDetector stop({1e-3, 0.5}, 0.2);
    stop.observe(0.0, 0.0); // before the release: not counted
    stop.observe(0.1, 0.0);
    stop.observe(0.2, 0.5);
    stop.observe(0.3, 5e-4); // quiet from 0.3
    stop.observe(0.6, 9e-4);
    stop.observe(0.7, 2e-3); // moves again: the spell restarts
    stop.observe(1.0, 1e-4);
    stop.observe(1.4, 1e-4);
    EXPECT_FALSE(stop.stopped());
    stop.observe(1.5, 1e-4);
    EXPECT_TRUE(stop.stopped());
    EXPECT_DOUBLE_EQ(stop.stop_time(), 1.0);
    stop.observe(1.6, 1.0); // once stopped, it stays stopped
    EXPECT_DOUBLE_EQ(stop.stop_time(), 1.0);
}

TEST(FlowStop, ReleaseTimeIsTheLastMotionsEnd) {
    std::vector<BoundaryPart> parts = {{"plate", MotionSchedule::stationary()},
                                       {"lid", MotionSchedule::removal(0.5)}};
    EXPECT_DOUBLE_EQ(release_time(parts), 0.5);
    parts.push_back({"cone", MotionSchedule::lift_then_removal({0, 0, 0.1}, 0, 0.3)});
    EXPECT_DOUBLE_EQ(release_time(parts), 3.0);
    parts.push_back({"pusher", MotionSchedule::translation({0.1, 0, 0}, 0)});
    EXPECT_EQ(release_time(parts), never);
    EXPECT_DOUBLE_EQ(release_time(std::vector<BoundaryPart>{}), 0);
}

TEST(FlowStop, LargestSpeed) {
    Particles p(3);
    const ParticleIndex a = add(p, Kind::mortar, {0, 0, 0});
    const ParticleIndex b = add(p, Kind::fibre, {1, 0, 0});
    p.v[0][a] = 3e-3;
    p.v[1][b] = 3e-3;
    p.v[2][b] = 4e-3;
    EXPECT_DOUBLE_EQ(largest_speed<3>(p), 5e-3);
}

TEST(Discharge, FractionAboveIsByMass) {
    Particles p(3);
    add(p, Kind::mortar, {0, 0, 0.3}, 2000, 1.0);
    add(p, Kind::fibre, {0, 0, 0.25}, 2000, 2.0);
    add(p, Kind::mortar, {0, 0, 0.2}, 2000, 3.0); // on the plane: not above
    add(p, Kind::mortar, {0, 0, 0.1}, 2000, 4.0);
    EXPECT_DOUBLE_EQ(fraction_above<3>(p, 0.2), 0.3);
    EXPECT_EQ(fraction_above<3>(Particles(3), 0.2), 0);
}

TEST(Discharge, MeanDownwardSpeedInTheOutlet) {
    Particles p(3);
    const ParticleIndex a = add(p, Kind::mortar, {0, 0, 0.21});
    const ParticleIndex b = add(p, Kind::mortar, {0.01, 0.01, 0.22});
    const ParticleIndex outside = add(p, Kind::mortar, {0.1, 0, 0.21});
    p.v[2][a] = -1.0;
    p.v[2][b] = -2.0;
    p.v[2][outside] = -9.0;
    EXPECT_DOUBLE_EQ(mean_downward_speed(p, {-0.015, -0.015, 0.2}, {0.015, 0.015, 0.23}), 1.5);
    EXPECT_EQ(mean_downward_speed(p, {1, 1, 1}, {2, 2, 2}), 0);
}

TEST(ChamberFill, MeanHeightIsTheVolumeOverTheFootprint) {
    // A 10 x 10 x 5 block of cells of dx in chamber 2 (x in [0.11, 0.21]): m / rho = dx^3.
    Particles p(3);
    const Real rho = 2065, mass = rho * dx * dx * dx;
    for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 10; ++j) {
            for (int k = 0; k < 5; ++k) {
                add(p, Kind::mortar, {0.12 + i * dx, 0.01 + j * dx, (k + 0.5) * dx}, rho, mass);
            }
        }
    }
    add(p, Kind::mortar, {0.05, 0.05, 0.001}, rho, mass); // in chamber 1
    const Real area = 0.1 * 0.14;
    EXPECT_NEAR(mean_fill_height(p, {0.11, 0}, {0.21, 0.14}), 500 * dx * dx * dx / area, 1e-15);
}

TEST(ChamberFill, FibresPassedAndHeldAtTheBars) {
    Particles p(3);
    // Fibre 0: centroid at x = 0.12 (passed); fibre 1: on the chamber-1 side of the middle
    // bar, its middle particle 1 mm from the bar's surface (held); fibre 2: in chamber 1, far
    // from the bars.
    for (int k = 0; k < 3; ++k) {
        add(p, Kind::fibre, {0.118 + k * 0.002, 0.07, 0.05}, 2000, 0.016, 0);
        add(p, Kind::fibre, {0.105 - 0.0065 - 0.001, 0.07 + (k - 1) * 0.002, 0.05}, 2000, 0.016, 1);
        add(p, Kind::fibre, {0.05, 0.02 + k * 0.002, 0.05}, 2000, 0.016, 2);
    }
    EXPECT_EQ(fibres_beyond(p, 0.11), 1u);
    const std::vector<std::array<Real, 2>> bars = {{0.105, 0.027}, {0.105, 0.07}, {0.105, 0.113}};
    EXPECT_EQ(fibres_at_bars(p, bars, 0.0065, 0.19, 0.002), 1u);
    EXPECT_EQ(fibres_at_bars(p, bars, 0.0065, 0.19, 0.0005), 0u); // beyond half a millimetre
    EXPECT_EQ(fibres_at_bars(p, bars, 0.0065, 0.04, 0.002), 0u);  // above the bars' top
}

} // namespace
} // namespace ecc
