// Dummy-particle layers (boundary/dummy_sampling.hpp): how many, where, and which normal.
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_sampling.hpp"

namespace ecc {
namespace {

TEST(DummySampling, LayersCoverTheSupport) {
    EXPECT_EQ(dummy_layer_count(1.3 * 0.01, 0.01), 3);
    EXPECT_EQ(dummy_layer_count(1.5 * 0.01, 0.01), 3);
    EXPECT_EQ(dummy_layer_count(2.0 * 0.01, 0.01), 4);
}

// A 2D open box of 10 x 6 cells, 3 layers: the shell below the floor (16 wide with the
// corners) and beside the walls up to the top: 3 * 16 + 2 * 3 * 6 = 84 dummies, each half a
// spacing off the lattice of the box's cells, outside the box, with the normal pointing
// back into it (diagonal in the corners).
TEST(DummySampling, OpenBox2DIsAShellWithFilledCorners) {
    const Real dx = 0.01;
    const auto dummies = dummy_open_box(2, {0, 0, 0}, {0.1, 0.06, 0}, dx, 3);
    ASSERT_EQ(dummies.size(), 84u);
    std::set<std::pair<long, long>> cells;
    for (const BoundarySample& s : dummies) {
        const Real i = s.position[0] / dx - 0.5, j = s.position[1] / dx - 0.5;
        EXPECT_NEAR(i, std::round(i), 1e-9);
        EXPECT_NEAR(j, std::round(j), 1e-9);
        cells.insert({std::lround(i), std::lround(j)});
        const bool inside = s.position[0] > 0 && s.position[0] < 0.1 && s.position[1] > 0;
        EXPECT_FALSE(inside);
        EXPECT_GE(s.position[0], -3 * dx);
        EXPECT_LE(s.position[0], 0.1 + 3 * dx);
        EXPECT_GE(s.position[1], -3 * dx);
        EXPECT_LE(s.position[1], 0.06);
        EXPECT_NEAR(std::hypot(s.normal[0], s.normal[1]), 1, 1e-12);
        // The normal points from the dummy toward the box.
        const Real toward_x = s.position[0] < 0 ? 1 : s.position[0] > 0.1 ? -1 : 0;
        const Real toward_z = s.position[1] < 0 ? 1 : 0;
        EXPECT_GT(s.normal[0] * toward_x + s.normal[1] * toward_z, 0.7);
    }
    EXPECT_EQ(cells.size(), dummies.size()); // no two on one site
    EXPECT_TRUE(cells.count({-3, -3}));      // the corner's far site
}

// A box 5.5 spacings high: its floor's layers and its walls' rows stay a spacing apart,
// on the rows of a fluid standing on the floor (z = (j + 1/2) dx), up to 6 rows.
TEST(DummySampling, AnOpenBoxsRowsAreASpacingApartWhateverItsHeight) {
    const Real dx = 0.01;
    const auto dummies = dummy_open_box(2, {0, 0, 0}, {0.1, 0.055, 0}, dx, 3);
    std::set<long> rows;
    for (const BoundarySample& s : dummies) {
        const Real j = s.position[1] / dx - 0.5;
        EXPECT_NEAR(j, std::round(j), 1e-9) << "z = " << s.position[1];
        rows.insert(std::lround(j));
        if (s.position[1] < 0) {
            EXPECT_NEAR(s.depth,
                        -s.position[1] * std::abs(s.normal[1]) +
                            std::max(Real(0), -s.position[0]) * std::abs(s.normal[0]) +
                            std::max(Real(0), s.position[0] - 0.1) * std::abs(s.normal[0]),
                        1e-12);
        }
    }
    EXPECT_EQ(*rows.begin(), -3);
    EXPECT_EQ(*rows.rbegin(), 5); // six rows above the floor: z up to 0.055 rounded to 0.06
}

// 3D: 4 x 4 x 2 cells, 2 layers: below the floor 8 x 8 x 2 = 128, beside the walls
// (8 x 8 - 4 x 4) x 2 = 96.
TEST(DummySampling, OpenBox3DCountsItsShell) {
    const auto dummies = dummy_open_box(3, {0, 0, 0}, {0.04, 0.04, 0.02}, 0.01, 2);
    EXPECT_EQ(dummies.size(), 128u + 96u);
}

// Extrusion: each surface sample gives `layers` dummies at depths (k + 1/2) dx behind it,
// with its normal.
TEST(DummySampling, LayersLieBehindTheSurface) {
    const Real dx = 0.01;
    const auto surface = sample_segment({0, 0, 0}, {0.1, 0, 0}, dx, {0, 1, 0});
    const auto dummies = dummy_layers(surface, dx, 3);
    ASSERT_EQ(dummies.size(), 3 * surface.size());
    for (std::size_t k = 0; k < dummies.size(); ++k) {
        const BoundarySample& s = dummies[k];
        EXPECT_NEAR(s.position[1], -(static_cast<Real>(k % 3) + 0.5) * dx, 1e-12);
        EXPECT_EQ(s.normal, surface[k / 3].normal);
    }
}

// A segment's dummies stand at the centres of its cells: 10 cells of a 0.1 m segment, 3
// layers, the rows ending dx / 2 inside its ends, each at its depth behind the face.
TEST(DummySampling, SegmentRowsEndInsideItsEnds) {
    const Real dx = 0.01;
    const auto dummies = dummy_segment({0, 0, 0}, {0.1, 0, 0}, dx, {0, 1, 0}, 3);
    ASSERT_EQ(dummies.size(), 30u);
    for (const BoundarySample& s : dummies) {
        EXPECT_GE(s.position[0], 0.5 * dx - 1e-12);
        EXPECT_LE(s.position[0], 0.1 - 0.5 * dx + 1e-12);
        EXPECT_NEAR(-s.position[1], s.depth, 1e-12);
        EXPECT_NEAR(s.normal[1], 1, 1e-12);
    }
}

// A cone frustum's rings lie behind its slant face at their depths, and an annulus's below
// (fluid under it) lie above it: every dummy at distance `depth` from its face, on the side
// away from the fluid, and each ring's count keeps the spacing ~dx.
TEST(DummySampling, FrustumAndAnnulusRingsLieBehindTheirFaces) {
    const Real dx = 0.01, bottom = 0.1, top = 0.05, height = 0.3;
    const Real slant = std::hypot(bottom - top, height);
    for (const BoundarySample& s :
         dummy_cone_frustum({0, 0, 0}, bottom, top, height, dx, SurfaceFacing::inward, 3)) {
        const Real r = std::hypot(s.position[0], s.position[1]);
        // Signed distance outward from the slant line r = bottom + (top - bottom) z / height.
        const Real outside =
            (r - bottom - (top - bottom) * s.position[2] / height) * height / slant;
        EXPECT_NEAR(outside, s.depth, 1e-9);
        EXPECT_LT(s.position[0] * s.normal[0] + s.position[1] * s.normal[1], 0); // faces the axis
    }
    const auto rim = dummy_annulus({0, 0, 0}, bottom, bottom + 1.5 * dx, dx, -1, 3);
    std::size_t per_layer = 0;
    for (const BoundarySample& s : rim) {
        EXPECT_NEAR(s.position[2], s.depth, 1e-12);
        EXPECT_EQ(s.normal[2], -1);
        per_layer += s.depth < dx ? 1 : 0;
    }
    // Two radial cells at r = 0.10375 and 0.11125 m: 65 + 70 dummies a layer.
    EXPECT_EQ(per_layer, 135u);
    EXPECT_EQ(rim.size(), 3 * per_layer);
}

// The U-box's bar (radius 6.5 mm at dx 4 mm): its first ring has 7 dummies, 51 degrees
// apart. Their patches (within half a spacing along each tangent, as the crossing check
// and the fibre contact take them) cover its surface at every angle: a point on the surface
// or 1.5 mm inside it lies in the patch of one, and within dx / 2 of its face.
TEST(DummySampling, ABarsFirstRingCoversItsSurface) {
    const Real dx = 0.004, radius = 0.0065, z = 0.05;
    const auto bar = dummy_vertical_cylinder({0, 0, 0}, radius, 0.1, dx, 3);
    BoundaryParticles walls(3);
    walls.add(bar, 0);
    for (const Real depth : {0.0, 0.0015}) {
        for (int i = 0; i < 360; ++i) {
            const Real angle = 2 * std::numbers::pi * i / 360, rho = radius - depth;
            bool covered = false;
            for (ParticleIndex k = 0; k < walls.size() && !covered; ++k) {
                const std::array<Real, 3> r = {rho * std::cos(angle) - walls.x[0][k],
                                               rho * std::sin(angle) - walls.x[1][k],
                                               z - walls.x[2][k]};
                const Real behind =
                    walls.depth[k] - (r[0] * walls.normal[0][k] + r[1] * walls.normal[1][k]);
                covered = walls.depth[k] < dx && std::abs(behind) < dummy_face_margin(dx) &&
                          within_dummy_patch<3>(walls, k, r);
            }
            EXPECT_TRUE(covered) << "angle " << i << " degrees, " << depth << " m inside";
        }
    }
}

} // namespace
} // namespace ecc
