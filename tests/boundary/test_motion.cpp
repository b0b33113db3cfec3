#include <gtest/gtest.h>

#include <vector>

#include "boundary/motion.hpp"
#include "boundary/wall_sampling.hpp"

namespace ecc {
namespace {

TEST(MotionSchedule, ConeLiftedAtATenthOfAMetreASecondFromZero) {
    const auto cone = MotionSchedule::translation({0, 0, 0.1}, 0);
    for (Real t : {0.0, 0.25, 1.0, 3.7}) {
        EXPECT_NEAR(cone.offset(t)[2], 0.1 * t, 1e-15);
        EXPECT_EQ(cone.offset(t)[0], 0);
        EXPECT_EQ(cone.velocity(t), (Vec3{0, 0, 0.1}));
        EXPECT_TRUE(cone.active(t));
    }
    EXPECT_EQ(cone.offset(-0.1), (Vec3{0, 0, 0}));
    EXPECT_EQ(cone.velocity(-0.1), (Vec3{0, 0, 0}));
}

TEST(MotionSchedule, TranslationStopsAtItsEndTime) {
    const auto lift = MotionSchedule::translation({0, 0.1, 0}, 0.5, 2.5);
    EXPECT_EQ(lift.offset(0.4)[1], 0);
    EXPECT_NEAR(lift.offset(1.5)[1], 0.1, 1e-15);
    EXPECT_NEAR(lift.offset(2.5)[1], 0.2, 1e-15);
    EXPECT_NEAR(lift.offset(9.0)[1], 0.2, 1e-15);
    EXPECT_EQ(lift.velocity(2.0)[1], 0.1);
    EXPECT_EQ(lift.velocity(2.5)[1], 0);
    EXPECT_THROW(MotionSchedule::translation({0, 0.1, 0}, 2, 1), std::invalid_argument);
}

TEST(MotionSchedule, GateRemovedInstantlyAtItsTime) {
    const auto gate = MotionSchedule::removal(0.5);
    EXPECT_TRUE(gate.active(0.0));
    EXPECT_TRUE(gate.active(0.4999));
    EXPECT_FALSE(gate.active(0.5));
    EXPECT_FALSE(gate.active(3.0));
    EXPECT_EQ(gate.offset(1.0), (Vec3{0, 0, 0}));
    EXPECT_EQ(gate.velocity(1.0), (Vec3{0, 0, 0}));
    EXPECT_FALSE(MotionSchedule::removal(0).active(0));
    EXPECT_TRUE(MotionSchedule::stationary().active(1e9));
}

TEST(MotionSchedule, GateLiftedClearThenRemoved) {
    const auto gate = MotionSchedule::lift_then_removal({0, 0, 0.5}, 1.0, 0.2);
    EXPECT_NEAR(gate.removal_time(), 1.4, 1e-15);
    EXPECT_TRUE(gate.active(1.3));
    EXPECT_NEAR(gate.offset(1.2)[2], 0.1, 1e-15);
    EXPECT_EQ(gate.velocity(1.2)[2], 0.5);
    EXPECT_FALSE(gate.active(1.4));
    EXPECT_NEAR(gate.offset(2.0)[2], 0.2, 1e-15);
    EXPECT_THROW(MotionSchedule::lift_then_removal({0, 0, 0}, 0, 0.2), std::invalid_argument);
}

TEST(MoveToTime, MovesEachPartByItsScheduleAndSwitchesRemovedPartsOff) {
    BoundaryParticles walls(2);
    walls.add(sample_segment({0, 0, 0}, {0.2, 0, 0}, 0.002, {0, 1, 0}), 0);         // plate
    walls.add(sample_segment({0.05, 0, 0}, {0.035, 0.06, 0}, 0.002, {1, 0, 0}), 1); // cone
    walls.add(sample_segment({0.15, 0, 0}, {0.15, 0.06, 0}, 0.002, {-1, 0, 0}), 2); // gate
    const std::vector<BoundaryPart> parts{{"plate", MotionSchedule::stationary()},
                                          {"cone", MotionSchedule::translation({0, 0.1, 0}, 0)},
                                          {"gate", MotionSchedule::removal(0.3)}};

    move_to_time(walls, parts, 0.5);
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const PartId p = walls.part[k];
        EXPECT_EQ(walls.x[0][k], walls.x0[0][k]);
        EXPECT_NEAR(walls.x[1][k], walls.x0[1][k] + (p == 1 ? 0.05 : 0), 1e-15);
        EXPECT_EQ(walls.v[0][k], 0);
        EXPECT_EQ(walls.v[1][k], p == 1 ? 0.1 : 0);
        EXPECT_EQ(walls.acting[k], p == 2 ? 0 : 1);
    }
    move_to_time(walls, parts, 0.0);
    for (std::size_t k = 0; k < walls.size(); ++k) {
        EXPECT_EQ(walls.x[1][k], walls.x0[1][k]);
        EXPECT_EQ(walls.acting[k], 1);
    }
    EXPECT_THROW(move_to_time(walls, std::span(parts).first(2), 0.1), std::out_of_range);
}

TEST(BoundaryParticles, ReorderMovesEveryFieldTogether) {
    BoundaryParticles walls(3);
    walls.add(sample_open_box_3d({0, 0, 0}, {0.01, 0.01, 0.01}, 0.005), 0);
    walls.add(
        sample_vertical_cylinder({0.005, 0.005, 0}, 0.002, 0.01, 0.005, SurfaceFacing::outward), 1);
    const BoundaryParticles before = walls;
    const std::size_t n = walls.size();
    std::vector<ParticleIndex> order(n);
    for (std::size_t i = 0; i < n; ++i) {
        order[i] = static_cast<ParticleIndex>((7 * i + 3) % n); // n is not a multiple of 7
    }
    ASSERT_NE(n % 7, 0u);
    walls.reorder(order);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = order[i];
        for (int d = 0; d < 3; ++d) {
            EXPECT_EQ(walls.x[d][i], before.x[d][j]);
            EXPECT_EQ(walls.x0[d][i], before.x0[d][j]);
            EXPECT_EQ(walls.normal[d][i], before.normal[d][j]);
            EXPECT_EQ(walls.tangent1[d][i], before.tangent1[d][j]);
            EXPECT_EQ(walls.tangent2[d][i], before.tangent2[d][j]);
        }
        for (int s = 0; s < 4; ++s) {
            EXPECT_EQ(walls.spacing[s][i], before.spacing[s][j]);
        }
        EXPECT_EQ(walls.part[i], before.part[j]);
    }
    EXPECT_THROW(walls.reorder(std::span(order).first(n - 1)), std::invalid_argument);
}

TEST(BoundaryParticles, AppendsToParticlesAsBoundaryKind) {
    BoundaryParticles walls(2);
    walls.add(sample_segment({0, 0, 0}, {0.01, 0, 0}, 0.002, {0, 1, 0}), 0);
    walls.v[0][2] = 0.3;
    Particles particles(2);
    const Real origin[2] = {1, 1};
    particles.add(Kind::mortar, origin, 2065, 0.008);
    walls.append_to(particles, 2065, 0.0);
    ASSERT_EQ(particles.size(), 1 + walls.size());
    for (std::size_t k = 0; k < walls.size(); ++k) {
        EXPECT_EQ(particles.kind[1 + k], Kind::boundary);
        EXPECT_EQ(particles.x[0][1 + k], walls.x[0][k]);
        EXPECT_EQ(particles.x[1][1 + k], walls.x[1][k]);
        EXPECT_EQ(particles.v[0][1 + k], walls.v[0][k]);
    }
    Particles three_d(3);
    EXPECT_THROW(walls.append_to(three_d, 2065, 0), std::invalid_argument);
}

} // namespace
} // namespace ecc
