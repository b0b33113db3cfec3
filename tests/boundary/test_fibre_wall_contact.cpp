#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "boundary/dummy_sampling.hpp"
#include "boundary/fibre_wall_contact.hpp"
#include "boundary/wall_sampling.hpp"
#include "partition_dummies_support.hpp"

namespace ecc {
namespace {

template <int D>
struct OneParticle {
    Particles p{D};
    std::size_t moved = 0;
};

// One particle of `kind` at x with velocity v, held off the walls `samples` at spacing dx.
template <int D>
OneParticle<D> hold(const std::vector<BoundarySample>& samples, Real dx, Kind kind,
                    const std::array<Real, D>& x, const std::array<Real, D>& v) {
    BoundaryParticles walls(D);
    walls.add(samples, 0);
    std::array<Real, D> lower, upper;
    lower.fill(-0.1);
    upper.fill(0.5);
    CellGrid<D> grid(lower, upper, 2.6 * dx, 0.1 * dx);
    grid.build(walls);
    OneParticle<D> out;
    out.p.add(kind, std::span<const Real>(x), 1000, 1e-6);
    for (int d = 0; d < D; ++d) {
        out.p.v[d][0] = v[d];
    }
    out.moved = hold_fibres_off_walls<D>(out.p, walls, grid, dx);
    return out;
}

// A 2D floor (y = 0, fluid above, three rows of dummies): a fibre particle 3 mm into it is
// put back on its surface, its velocity into it removed and the tangential part kept; one
// above the floor, one deeper than dx / 2 (the crossing check's) and a mortar particle are
// left as they are.
TEST(FibreWallContact, AFibreParticleBehindAFloorGoesBackOntoIt) {
    const Real dx = 0.01;
    const auto floor = dummy_segment({0, 0, 0}, {0.3, 0, 0}, dx, {0, 1, 0}, 3);
    auto into = hold<2>(floor, dx, Kind::fibre, {0.052, -0.003}, {0.1, -0.2});
    EXPECT_EQ(into.moved, 1u);
    EXPECT_NEAR(into.p.x[1][0], 0, 1e-15);
    EXPECT_DOUBLE_EQ(into.p.x[0][0], 0.052);
    EXPECT_NEAR(into.p.v[1][0], 0, 1e-15);
    EXPECT_DOUBLE_EQ(into.p.v[0][0], 0.1);

    auto leaving = hold<2>(floor, dx, Kind::fibre, {0.052, -0.003}, {0.1, 0.2});
    EXPECT_NEAR(leaving.p.x[1][0], 0, 1e-15);
    EXPECT_DOUBLE_EQ(leaving.p.v[1][0], 0.2); // already leaving: the contact does not pull

    for (const auto& [kind, y] : {std::pair{Kind::fibre, 0.002}, std::pair{Kind::fibre, -0.006},
                                  std::pair{Kind::mortar, -0.003}}) {
        auto untouched = hold<2>(floor, dx, kind, {0.052, y}, {0.1, -0.2});
        EXPECT_EQ(untouched.moved, 0u) << to_string(kind) << " at y = " << y;
        EXPECT_DOUBLE_EQ(untouched.p.x[1][0], y);
        EXPECT_DOUBLE_EQ(untouched.p.v[1][0], -0.2);
    }
}

// The U-box's bar (radius 6.5 mm, dx 4 mm, a first ring of 7 dummies): a fibre particle
// 1.5 mm inside it, as the stopped run's was, midway between two of the ring's dummies,
// goes back out onto their faces (the planes tangent to the bar at them, which meet at
// R / cos(pi / 7) from the axis).
TEST(FibreWallContact, AFibreParticleInsideABarGoesBackOutToItsSurface) {
    const Real dx = 0.004, radius = 0.0065;
    const auto bar = dummy_vertical_cylinder({0.2, 0.2, 0}, radius, 0.1, dx, 3);
    const Real angle = std::numbers::pi / 7, inside = radius - 0.0015;
    const std::array<Real, 3> x = {0.2 + inside * std::cos(angle), 0.2 + inside * std::sin(angle),
                                   0.05};
    auto held = hold<3>(bar, dx, Kind::fibre, x, {-0.1, 0, 0});
    ASSERT_EQ(held.moved, 1u);
    const Real r = std::hypot(held.p.x[0][0] - 0.2, held.p.x[1][0] - 0.2);
    EXPECT_GE(r, radius - 1e-12);
    EXPECT_LE(r, radius / std::cos(std::numbers::pi / 7) + 1e-12);
    EXPECT_DOUBLE_EQ(held.p.x[2][0], 0.05);
    // Its velocity into the bar is gone: it moves along the bar's surface or away.
    EXPECT_GE(held.p.v[0][0] * std::cos(angle) + held.p.v[1][0] * std::sin(angle), -1e-15);
}

// The U-box partition (10 mm, a set of layers per face): a fibre
// particle 1 mm into its right face goes back to that face, not through to the left one; a
// particle 2 mm in front of the left face beside its lower edge lies in the bottom face's
// edge patch, behind that face's plane, and is left where it is (it is in the fluid).
TEST(FibreWallContact, AThinSheetHoldsAFibreOnTheFaceItCameThrough) {
    const Real dx = 0.004;
    const test::PartitionGeometry g;
    const Real right_face = g.face + g.thickness;
    const auto sheet = test::partition_dummies(dx, g);
    auto right = hold<3>(sheet, dx, Kind::fibre, {right_face - 0.001, 0.07, 0.25}, {-0.1, 0, 0});
    EXPECT_EQ(right.moved, 1u);
    EXPECT_NEAR(right.p.x[0][0], right_face, 1e-12);
    EXPECT_NEAR(right.p.v[0][0], 0, 1e-15);

    auto beside_edge = hold<3>(sheet, dx, Kind::fibre, {0.098, 0.07, 0.1905}, {0, 0, 0.1});
    EXPECT_EQ(beside_edge.moved, 0u);
    EXPECT_DOUBLE_EQ(beside_edge.p.x[2][0], 0.1905);
    EXPECT_DOUBLE_EQ(beside_edge.p.v[2][0], 0.1);
}

} // namespace
} // namespace ecc
