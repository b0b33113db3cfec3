#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "boundary/packed_walls.hpp"
#include "boundary/wall_force.hpp"
#include "boundary/wall_sampling.hpp"
#include "sph/kernels.hpp"

namespace ecc {
namespace {

constexpr Real dx = 0.002;
constexpr Real fill_height = 0.06;
const Real c0 = 10 * std::sqrt(9.81 * fill_height);

WallForceParameters parameters(int dimension, Real h) {
    WallForceParameters p;
    p.smoothing_length = h;
    p.particle_spacing = dx;
    p.reference_sound_speed = c0;
    p.wall_viscosity = default_wall_viscosity(dimension);
    p.depth.mode = DepthRamp::Mode::uniform;
    return p;
}

// A boundary particle at the origin of a floor (normal +z), at rest.
template <int D>
WallPoint<D, Real> floor_point(Real spacing_minus = dx, Real spacing_plus = dx) {
    WallPoint<D, Real> k{};
    k.normal[D - 1] = 1;
    k.tangent[0][0] = 1;
    if constexpr (D == 3) {
        k.tangent[1][1] = 1;
    }
    for (int j = 0; j < D - 1; ++j) {
        k.spacing[spacing_slot(j, false)] = spacing_minus;
        k.spacing[spacing_slot(j, true)] = spacing_plus;
    }
    k.acting = 1;
    return k;
}

WallForceTarget<2> target_2d(Real x, Real z, Real vx = 0, Real vz = 0) {
    WallForceTarget<2> a;
    a.position = {x, z};
    a.velocity = {vx, vz};
    a.sound_speed = c0;
    a.volume = dx * dx;
    return a;
}

class WallForce2d : public ::testing::Test {
protected:
    Real h = 1.3 * dx;
    WallForceModel<2> model{parameters(2, h)};
    CubicSplineKernel<2> kernel{h};
    Real amplitude_at_rest = 0.01 * c0 * c0 / h; // beta = 1 at coef_c = 10
};

TEST_F(WallForce2d, NoForceOnAParticleThatHasCrossedTheWall) {
    const auto k = floor_point<2>();
    for (Real z : {0.0, -1e-6, -0.5 * dx, -h}) {
        const auto a = target_2d(0.1 * dx, z, 0.2, -0.3);
        EXPECT_EQ(model.repulsion(a, k), 0);
        EXPECT_EQ(model.friction(kernel, a, k), 0);
        const auto acc = model.acceleration(kernel, a, k);
        EXPECT_EQ(acc[0], 0);
        EXPECT_EQ(acc[1], 0);
    }
}

TEST_F(WallForce2d, NoRepulsionAtOrBeyondTwoH) {
    const auto k = floor_point<2>();
    EXPECT_EQ(model.repulsion(target_2d(0, 2 * h), k), 0);
    EXPECT_EQ(model.repulsion(target_2d(0, 2.5 * h), k), 0);
    EXPECT_GT(model.repulsion(target_2d(0, 1.99 * h), k), 0);
}

TEST_F(WallForce2d, RepulsionFollowsTheProfileR) {
    const auto k = floor_point<2>();
    for (Real psi : {0.01 * h, 0.2 * h, 0.5 * h, h, 1.7 * h, 1.999 * h}) {
        const Real q = psi / (2 * h);
        const Real expected = amplitude_at_rest * (1 - q) / std::sqrt(q);
        EXPECT_NEAR(model.repulsion(target_2d(0, psi), k), expected, 1e-12 * expected);
        EXPECT_NEAR(repulsion_profile(q, amplitude_at_rest), expected, 1e-12 * expected);
    }
}

TEST_F(WallForce2d, AmplitudeBranchesOnTheNormalVelocity) {
    const Real beta = 2; // coef_c = 20
    EXPECT_NEAR(repulsion_amplitude(c0, -0.3, beta, h), 0.01 * c0 * c0 / (beta * beta * h), 1e-12);
    EXPECT_NEAR(repulsion_amplitude(c0, 0.0, beta, h), 0.01 * c0 * c0 / (beta * beta * h), 1e-12);
    EXPECT_NEAR(repulsion_amplitude(c0, 0.3, beta, h),
                (0.01 * c0 * c0 / (beta * beta) - c0 * 0.3 / beta) / h, 1e-9);
}

TEST_F(WallForce2d, VelocityFactorGrowsWhenApproachingAndSaturates) {
    EXPECT_EQ(velocity_factor(0.1, 20, c0), 0);
    EXPECT_EQ(velocity_factor(0.0, 20, c0), 0);
    EXPECT_NEAR(velocity_factor(-0.05, 20, c0), 20 * 0.05 / c0, 1e-15);
    EXPECT_EQ(velocity_factor(-10.0, 20, c0), 1);
    // The approaching particle feels eps = 1 + eps_u (uniform eps_z).
    const auto k = floor_point<2>();
    const Real q = 0.5 * h / (2 * h);
    const Real expected = amplitude_at_rest * (1 - q) / std::sqrt(q) * (1 + 20 * 0.05 / c0);
    EXPECT_NEAR(model.repulsion(target_2d(0, 0.5 * h, 0, -0.05), k), expected, 1e-12 * expected);
}

TEST(WallForceWindow, IsOneAtTheParticleZeroBeyondTheSpacingAndContinuous) {
    EXPECT_EQ(tangential_window(0.0, dx), 1);
    EXPECT_EQ(tangential_window(dx, dx), 0);
    EXPECT_EQ(tangential_window(-1.5 * dx, dx), 0);
    EXPECT_NEAR(tangential_window(dx * (1 - 1e-9), dx), 0, 1e-16);
    EXPECT_NEAR(tangential_window(0.5 * dx, dx), 0.5, 1e-15);
    for (Real xi = -dx; xi <= dx; xi += dx / 64) {
        EXPECT_NEAR(tangential_window(xi + 1e-12, dx), tangential_window(xi, dx), 1e-8);
        EXPECT_EQ(tangential_window(xi, dx), tangential_window(-xi, dx));
    }
}

TEST(WallForceWindow, ItsCosineIsTheLibrarysToRoundOff) {
    // cosine_to_half_pi's series against std::cos over [0, pi/2], and the window against
    // model.md's 1/2 (1 + cos(pi |xi|/Db)): a few ulp of 1.
    for (int i = 0; i <= 1000; ++i) {
        const Real theta = 0.5 * std::numbers::pi * i / 1000;
        EXPECT_NEAR(cosine_to_half_pi(theta), std::cos(theta), 4e-16) << theta;
        const Real xi = dx * i / 1000;
        const Real window = i < 1000 ? 0.5 * (1 + std::cos(std::numbers::pi * xi / dx)) : 0;
        EXPECT_NEAR(tangential_window(xi, dx), window, 4e-16) << xi;
    }
}

TEST(WallForceWindow, TwoNeighboursPartitionUnity) {
    // A particle between boundary particles at 0 and Db: P(xi) + P(xi - Db) = 1.
    for (Real db : {0.002, 0.004, 0.0013}) {
        for (int i = 0; i <= 100; ++i) {
            const Real xi = db * i / 100;
            EXPECT_NEAR(tangential_window(xi, db) + tangential_window(xi - db, db), 1, 1e-12);
        }
    }
}

TEST_F(WallForce2d, UsesTheSpacingOnXisSide) {
    const auto k = floor_point<2>(dx, 2 * dx);
    const Real psi = 0.5 * h;
    const Real full = model.repulsion(target_2d(0, psi), k);
    EXPECT_NEAR(model.repulsion(target_2d(1.5 * dx, psi), k), full * tangential_window(1.5, 2.0),
                1e-12 * full);
    EXPECT_EQ(model.repulsion(target_2d(-1.5 * dx, psi), k), 0);
}

TEST_F(WallForce2d, SampledFloorGivesAUniformNormalForceAlongIt) {
    BoundaryParticles walls(2);
    walls.add(sample_segment({0, 0, 0}, {0.1, 0, 0}, dx, {0, 1, 0}), 0);
    const Real psi = 0.7 * dx;
    const Real q = psi / (2 * h);
    const Real expected = amplitude_at_rest * (1 - q) / std::sqrt(q);
    for (int i = 0; i <= 20; ++i) {
        const auto a = target_2d(0.05 + dx * i / 20, psi);
        Real ax = 0, az = 0;
        for (std::size_t k = 0; k < walls.size(); ++k) {
            const auto acc = model.acceleration(kernel, a, wall_point<2>(walls, k));
            ax += acc[0];
            az += acc[1];
        }
        EXPECT_NEAR(az, expected, 1e-12 * expected);
        EXPECT_EQ(ax, 0);
    }
}

TEST(WallForce3d, AlphaScalesTheSampledPlaneForce) {
    const Real h = 1.5 * dx;
    const WallForceModel<3> model(parameters(3, h));
    EXPECT_NEAR(model.alpha(), dx / (std::numbers::pi * h), 1e-15);
    const CubicSplineKernel<3> kernel(h);
    BoundaryParticles walls(3);
    walls.add(sample_axis_aligned_rectangle(2, 1, {0, 0, 0}, {0.04, 0.04, 0}, dx), 0);
    const Real psi = 0.6 * dx;
    const Real q = psi / (2 * h);
    const Real expected = model.alpha() * 0.01 * c0 * c0 / h * (1 - q) / std::sqrt(q);
    for (const auto& offset : {std::array<Real, 2>{0, 0}, {0.3, 0.7}, {0.5, 0.5}, {0.9, 0.1}}) {
        WallForceTarget<3> a;
        a.position = {0.02 + offset[0] * dx, 0.02 + offset[1] * dx, psi};
        a.sound_speed = c0;
        a.volume = dx * dx * dx;
        std::array<Real, 3> sum{};
        for (std::size_t k = 0; k < walls.size(); ++k) {
            const auto acc = model.acceleration(kernel, a, wall_point<3>(walls, k));
            for (int d = 0; d < 3; ++d) {
                sum[d] += acc[d];
            }
        }
        EXPECT_NEAR(sum[2], expected, 1e-12 * expected);
        EXPECT_EQ(sum[0], 0);
        EXPECT_EQ(sum[1], 0);
    }
}

TEST_F(WallForce2d, FrictionOpposesTheRelativeTangentialVelocity) {
    auto k = floor_point<2>();
    const Real psi = 0.8 * dx;
    const auto sliding = target_2d(0.3 * dx, psi, 0.1, 0);
    const Real drag = model.friction(kernel, sliding, k);
    EXPECT_LT(drag, 0);
    const auto acc = model.acceleration(kernel, sliding, k);
    EXPECT_LT(acc[0], 0);
    // Its value: (m/rho) nu_w (r . grad W)/(r^2 + 0.01 h^2) (v_a - v_k).
    const Real r2 = 0.09 * dx * dx + psi * psi;
    const Real expected =
        dx * dx * 0.55 * kernel.gradient_factor(std::sqrt(r2)) * r2 / (r2 + 0.01 * h * h) * 0.1;
    EXPECT_NEAR(acc[0], expected, 1e-12 * std::abs(expected));

    // A wall moving along itself drags the resting particle with it.
    k.velocity = {0.2, 0};
    EXPECT_GT(model.acceleration(kernel, target_2d(0.3 * dx, psi), k)[0], 0);

    // No relative velocity, no friction.
    const auto together = target_2d(0.3 * dx, psi, 0.2, 0);
    EXPECT_EQ(model.acceleration(kernel, together, k)[0], 0);
}

TEST_F(WallForce2d, RemovedWallParticlesDoNotAct) {
    auto k = floor_point<2>();
    k.acting = 0;
    const auto acc = model.acceleration(kernel, target_2d(0, 0.5 * dx, 0.1, -0.1), k);
    EXPECT_EQ(acc[0], 0);
    EXPECT_EQ(acc[1], 0);
}

TEST(WallForceDepth, SphysicsRampFromTheFillLevelToTheBottom) {
    DepthRamp ramp;
    ramp.datum = 0.01;
    ramp.fill_height = 0.3;
    const Real below = 0.011;                           // a fluid particle below the fill level
    EXPECT_EQ(depth_factor(ramp, 0.01, below, 0.0), 1); // at the bottom
    EXPECT_EQ(depth_factor(ramp, 0.01 + 0.3 * 0.019, below, 0.0), 1); // within 2 % of it
    EXPECT_NEAR(depth_factor(ramp, 0.01 + 0.15, below, 0.0), 0.52, 1e-14);
    EXPECT_NEAR(depth_factor(ramp, 0.01 + 0.3, below, 0.0), 0.02, 1e-14);
    EXPECT_NEAR(depth_factor(ramp, 0.01 + 0.15, 0.32, 0.0), 0.02, 1e-14); // a above the fill
    EXPECT_EQ(depth_factor(ramp, 0.0, below, 0.0), 1);                    // below the datum
    // A moving boundary particle adds its dynamic head |v|^2/(2 g H).
    EXPECT_NEAR(depth_factor(ramp, 0.01 + 0.15, below, 0.01), 0.52 + 0.01 / (2 * 9.81 * 0.3),
                1e-14);
    ramp.mode = DepthRamp::Mode::uniform;
    EXPECT_EQ(depth_factor(ramp, 0.01 + 0.15, below, 0.0), 1);
}

TEST_F(WallForce2d, BatchMatchesScalar) {
    WallForceParameters p = parameters(2, h);
    p.depth = {DepthRamp::Mode::sphysics, 0, fill_height, 9.81};
    const WallForceModel<2> ramped(p);
    BoundaryParticles walls(2);
    walls.add(sample_segment({0, 0, 0}, {0.02, 0.004, 0}, dx, {0, 1, 0}), 0);
    for (std::size_t k = 0; k < walls.size(); ++k) {
        walls.v[0][k] = 0.01 * k;
        walls.v[1][k] = 0.03 - 0.005 * k;
    }
    walls.acting[3] = 0;
    const auto a = target_2d(0.0041, 0.0027, 0.05, -0.02);
    // Batches as a neighbour list gives them: scattered boundary particles, from their rows.
    PackedWalls<2> packed;
    packed.pack(walls);
    std::vector<ParticleIndex> scattered(simd::lanes);
    for (std::size_t first = 0; first < walls.size(); ++first) {
        for (std::size_t lane = 0; lane < simd::lanes; ++lane) {
            scattered[lane] = static_cast<ParticleIndex>((first + 3 * lane) % walls.size());
        }
        const auto batch = ramped.acceleration(
            kernel, a,
            load_wall_point<2, simd::RealBatch>(packed, pair_loop::Gathered{scattered.data()}));
        for (std::size_t lane = 0; lane < simd::lanes; ++lane) {
            const auto scalar =
                ramped.acceleration(kernel, a, wall_point<2>(walls, scattered[lane]));
            for (int d = 0; d < 2; ++d) {
                EXPECT_NEAR(batch[d].get(lane), scalar[d], 1e-12 * (1 + std::abs(scalar[d])));
            }
        }
    }
}

} // namespace
} // namespace ecc
