#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "boundary/wall_sampling.hpp"

namespace ecc {
namespace {

constexpr Real dx = 0.002;

void expect_orthonormal_frame(const BoundarySample& s, int dimension) {
    EXPECT_NEAR(norm(s.normal), 1, 1e-14);
    EXPECT_NEAR(norm(s.tangent1), 1, 1e-14);
    EXPECT_NEAR(dot(s.normal, s.tangent1), 0, 1e-14);
    if (dimension == 3) {
        EXPECT_NEAR(norm(s.tangent2), 1, 1e-14);
        EXPECT_NEAR(dot(s.normal, s.tangent2), 0, 1e-14);
        EXPECT_NEAR(dot(s.tangent1, s.tangent2), 0, 1e-14);
    }
}

int count_at(const std::vector<BoundarySample>& samples, const Vec3& p) {
    int n = 0;
    for (const auto& s : samples) {
        n += norm(s.position - p) < 1e-12 ? 1 : 0;
    }
    return n;
}

TEST(WallSampling, SegmentCountAndSpacingAreExact) {
    const auto samples = sample_segment({0, 0, 0}, {0.1, 0, 0}, dx, {0, 1, 0});
    ASSERT_EQ(samples.size(), 51u);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        EXPECT_NEAR(samples[i].position[0], i * dx, 1e-15);
        EXPECT_EQ(samples[i].position[1], 0);
        EXPECT_NEAR(samples[i].spacing[0], dx, 1e-15);
        EXPECT_NEAR(samples[i].spacing[1], dx, 1e-15);
        EXPECT_EQ(samples[i].normal, (Vec3{0, 1, 0}));
        expect_orthonormal_frame(samples[i], 2);
    }
}

TEST(WallSampling, SegmentOfNonMultipleLengthKeepsItsEndsAndAnEvenSpacing) {
    const Real length = 0.1007; // 50.35 dx: 50 intervals
    const auto samples = sample_segment({0, 0, 0}, {length, 0, 0}, dx, {0, 1, 0});
    ASSERT_EQ(samples.size(), 51u);
    EXPECT_NEAR(samples.back().position[0], length, 1e-15);
    for (const auto& s : samples) {
        EXPECT_NEAR(s.spacing[0], length / 50, 1e-15);
        EXPECT_NEAR(s.spacing[1], length / 50, 1e-15);
    }
}

TEST(WallSampling, SegmentNormalPointsToTheFluidSide) {
    // A 2D cone wall, from the bottom right up to the top right, material on its left.
    const Vec3 bottom{0.1, 0, 0};
    const Vec3 top{0.05, 0.3, 0};
    for (const Vec3 toward : {Vec3{-1, 0, 0}, Vec3{1, 0, 0}}) {
        const auto samples = sample_segment(bottom, top, dx, toward);
        for (const auto& s : samples) {
            EXPECT_GT(dot(s.normal, toward), 0);
            EXPECT_NEAR(dot(s.tangent1, top - bottom), norm(top - bottom), 1e-14);
            expect_orthonormal_frame(s, 2);
        }
    }
    EXPECT_THROW(sample_segment(bottom, top, dx, top - bottom), std::invalid_argument);
}

TEST(WallSampling, RectangleCountsSpacingsAndFrame) {
    const Vec3 edge1{0.06, 0.08, 0}; // length 0.1: 25 intervals at 4 mm
    const Vec3 edge2{0, 0, 0.052};   // 13 intervals
    const Real r0 = 0.004;
    const Vec3 toward{0.8, -0.6, 0.3};
    const auto samples = sample_rectangle({0.01, 0.02, 0.03}, edge1, edge2, r0, toward);
    ASSERT_EQ(samples.size(), 26u * 14u);
    const Vec3 expected_normal{0.8, -0.6, 0};
    for (const auto& s : samples) {
        EXPECT_NEAR(norm(s.normal - expected_normal), 0, 1e-14);
        EXPECT_NEAR(s.spacing[0], 0.1 / 25, 1e-15);
        EXPECT_NEAR(s.spacing[1], 0.1 / 25, 1e-15);
        EXPECT_NEAR(s.spacing[2], 0.052 / 13, 1e-15);
        EXPECT_NEAR(s.spacing[3], 0.052 / 13, 1e-15);
        expect_orthonormal_frame(s, 3);
    }
    EXPECT_EQ(count_at(samples, Vec3{0.01, 0.02, 0.03} + edge1 + edge2), 1);
    EXPECT_THROW(sample_rectangle({0, 0, 0}, edge1, {0.01, 0, 0.05}, r0, toward),
                 std::invalid_argument);
}

TEST(WallSampling, AxisAlignedRectangleNormalFollowsTheFluidSide) {
    const auto lid = sample_axis_aligned_rectangle(2, -1, {0, 0, 0.24}, {0.03, 0.03, 0.24}, dx);
    ASSERT_EQ(lid.size(), 16u * 16u);
    for (const auto& s : lid) {
        EXPECT_EQ(s.normal, (Vec3{0, 0, -1}));
        EXPECT_EQ(s.position[2], 0.24);
        expect_orthonormal_frame(s, 3);
    }
}

TEST(WallSampling, CylinderParticlesLieOnTheSurfaceWithOutwardNormals) {
    const Vec3 centre{0.1, 0.05, 0};
    const Real radius = 0.0065;
    const Real height = 0.188; // 47 rings of intervals
    const auto samples =
        sample_vertical_cylinder(centre, radius, height, 0.004, SurfaceFacing::outward);
    const int per_ring = static_cast<int>(std::lround(2 * std::numbers::pi * radius / 0.004));
    ASSERT_EQ(samples.size(), static_cast<std::size_t>(per_ring * 48));
    for (const auto& s : samples) {
        const Real dxc = s.position[0] - centre[0];
        const Real dyc = s.position[1] - centre[1];
        EXPECT_NEAR(std::hypot(dxc, dyc), radius, 1e-12);
        EXPECT_GE(s.position[2], -1e-15);
        EXPECT_LE(s.position[2], height + 1e-15);
        EXPECT_NEAR(norm(s.normal - Vec3{dxc / radius, dyc / radius, 0}), 0, 1e-12);
        EXPECT_NEAR(s.spacing[0], 2 * std::numbers::pi * radius / per_ring, 1e-15);
        expect_orthonormal_frame(s, 3);
    }
}

TEST(WallSampling, FrustumParticlesLieOnTheSurfaceWithInwardAnalyticNormals) {
    // The slump cone: 200 mm at the bottom, 100 mm at the top, 300 mm tall.
    const Vec3 centre{0.5, 0.4, 0.01};
    const Real bottom = 0.1, top = 0.05, height = 0.3;
    const auto samples =
        sample_cone_frustum(centre, bottom, top, height, 0.004, SurfaceFacing::inward);
    ASSERT_FALSE(samples.empty());
    for (const auto& s : samples) {
        const Real dxc = s.position[0] - centre[0];
        const Real dyc = s.position[1] - centre[1];
        const Real z = s.position[2] - centre[2];
        const Real rho = std::hypot(dxc, dyc);
        EXPECT_NEAR(rho, bottom + (top - bottom) * z / height, 1e-12);
        // Inward normal: minus the normalised gradient of rho - R(z).
        const Vec3 gradient{dxc / rho, dyc / rho, -(top - bottom) / height};
        EXPECT_NEAR(norm(s.normal + (1 / norm(gradient)) * gradient), 0, 1e-12);
        EXPECT_LT(dxc * s.normal[0] + dyc * s.normal[1], 0); // toward the axis
        expect_orthonormal_frame(s, 3);
    }
}

TEST(WallSampling, OpenBox2dDuplicatesItsCorners) {
    const auto samples = sample_open_box_2d({0, 0, 0}, {0.1, 0.06, 0}, dx);
    ASSERT_EQ(samples.size(), 51u + 31u + 31u);
    for (const Vec3 corner : {Vec3{0, 0, 0}, Vec3{0.1, 0, 0}}) {
        EXPECT_EQ(count_at(samples, corner), 2);
    }
    Vec3 normal_sum{};
    for (const auto& s : samples) {
        if (norm(s.position) < 1e-12) {
            normal_sum = normal_sum + s.normal;
        }
        // Inward: toward the box's centre line.
        EXPECT_GT(dot(s.normal, Vec3{0.05, 0.03, 0} - s.position), 0);
    }
    EXPECT_NEAR(norm(normal_sum - Vec3{1, 1, 0}), 0, 1e-15);
}

TEST(WallSampling, OpenBox3dDuplicatesEdgesAndCornersOncePerWall) {
    const Vec3 lower{0, 0, 0}, upper{0.3, 0.15, 0.15};
    const Real r0 = 0.005; // 60 x 30 x 30 intervals
    const auto samples = sample_open_box_3d(lower, upper, r0);
    const std::size_t nx = 61, ny = 31, nz = 31;
    ASSERT_EQ(samples.size(), nx * ny + 2 * ny * nz + 2 * nx * nz);
    EXPECT_EQ(count_at(samples, lower), 3);
    EXPECT_EQ(count_at(samples, {0.3, 0.15, 0}), 3);
    EXPECT_EQ(count_at(samples, {0, 0, 0.15}), 2);
    for (const auto& s : samples) {
        EXPECT_GT(dot(s.normal, Vec3{0.15, 0.075, 0.075} - s.position), 0);
        expect_orthonormal_frame(s, 3);
    }
}

TEST(WallSampling, PlanarPolygonOfARectangleIsTheRectangle) {
    // The same rows and particles as sample_rectangle, in the same order.
    const auto polygon = sample_planar_polygon(
        {{0, 0, 0}, {0.02, 0, 0}, {0.02, 0, 0.01}, {0, 0, 0.01}}, dx, {0, 1, 0});
    const auto rectangle = sample_rectangle({0, 0, 0}, {0.02, 0, 0}, {0, 0, 0.01}, dx, {0, 1, 0});
    ASSERT_EQ(polygon.size(), rectangle.size());
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        EXPECT_NEAR(norm(polygon[i].position - rectangle[i].position), 0, 1e-15) << i;
        EXPECT_EQ(polygon[i].normal, (Vec3{0, 1, 0}));
        for (int k = 0; k < 4; ++k) {
            EXPECT_NEAR(polygon[i].spacing[k], rectangle[i].spacing[k], 1e-15);
        }
        expect_orthonormal_frame(polygon[i], 3);
    }
}

TEST(WallSampling, PlanarPolygonRowsSpanTheFunnelFace) {
    // The V-funnel's face: an outlet 30 wide and 30 high under a taper to 270 over 240 (mm),
    // in the plane y = 0 with the fluid at +y.
    const Real wo = 0.015, wt = 0.135, neck = 0.03, top = 0.27, step = 0.004;
    const auto samples = sample_planar_polygon(
        {{-wo, 0, 0}, {wo, 0, 0}, {wo, 0, neck}, {wt, 0, top}, {-wt, 0, top}, {-wo, 0, neck}}, step,
        {0, 1, 0});
    const int rows = sample_intervals(top, step);
    const Real row_step = top / rows;
    std::map<long, std::pair<Real, Real>> extent; // row -> (min x, max x)
    for (const auto& s : samples) {
        EXPECT_EQ(s.position[1], 0);
        EXPECT_EQ(s.normal, (Vec3{0, 1, 0}));
        EXPECT_NEAR(s.spacing[2], row_step, 1e-15);
        expect_orthonormal_frame(s, 3);
        const long row = std::lround(s.position[2] / row_step);
        EXPECT_NEAR(s.position[2], row * row_step, 1e-12);
        auto [it, fresh] = extent.try_emplace(row, s.position[0], s.position[0]);
        it->second.first = std::min(it->second.first, s.position[0]);
        it->second.second = std::max(it->second.second, s.position[0]);
    }
    ASSERT_EQ(extent.size(), static_cast<std::size_t>(rows + 1));
    for (const auto& [row, range] : extent) { // each row reaches the outline on both sides
        const Real z = row * row_step;
        const Real half = z <= neck ? wo : wo + (wt - wo) * (z - neck) / (top - neck);
        EXPECT_NEAR(range.first, -half, 1e-12) << z;
        EXPECT_NEAR(range.second, half, 1e-12) << z;
    }
}

TEST(WallSampling, PlanarPolygonRejectsABentOutline) {
    EXPECT_THROW(sample_planar_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}}, dx, {0, 0, 1}),
                 std::invalid_argument);
    EXPECT_THROW(sample_planar_polygon({{0, 0, 0}, {1, 0, 0}}, dx, {0, 0, 1}),
                 std::invalid_argument);
}

} // namespace
} // namespace ecc
