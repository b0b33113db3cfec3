#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "boundary/packed_walls.hpp"

namespace ecc {
namespace {

// Boundary particles whose every field of every particle holds a different value.
BoundaryParticles distinct_walls(int dimension, std::size_t n) {
    BoundaryParticles walls(dimension);
    walls.add(std::vector<BoundarySample>(n), 0);
    Real value = 1;
    walls.for_each_field([&](auto& field) {
        for (auto& x : field) {
            x = static_cast<std::remove_reference_t<decltype(x)>>(value);
            value += 1;
        }
    });
    return walls;
}

template <int D>
void expect_same_point(const WallPoint<D, Real>& expected,
                       const WallPoint<D, pair_loop::Batch>& got, std::size_t lane) {
    for (int d = 0; d < D; ++d) {
        EXPECT_EQ(got.position[d].get(lane), expected.position[d]);
        EXPECT_EQ(got.velocity[d].get(lane), expected.velocity[d]);
        EXPECT_EQ(got.normal[d].get(lane), expected.normal[d]);
        for (int j = 0; j < D - 1; ++j) {
            EXPECT_EQ(got.tangent[j][d].get(lane), expected.tangent[j][d]);
        }
    }
    for (int s = 0; s < 2 * (D - 1); ++s) {
        EXPECT_EQ(got.spacing[s].get(lane), expected.spacing[s]);
    }
    EXPECT_EQ(got.acting.get(lane), expected.acting);
}

// Every field of a scattered batch of boundary particles (as a neighbour list gives
// them) and of one particle comes out of the rows as the particle arrays hold it.
template <int D>
void check_rows_hold_every_field() {
    const std::size_t n = 5 * simd::lanes + 3;
    const BoundaryParticles walls = distinct_walls(D, n);
    PackedWalls<D> packed;
    packed.pack(walls);
    std::vector<ParticleIndex> scattered(simd::lanes);
    for (std::size_t first = 0; first < n; ++first) {
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            scattered[l] = static_cast<ParticleIndex>((first + 7 * (simd::lanes - l)) % n);
        }
        const auto batch =
            load_wall_point<D, pair_loop::Batch>(packed, pair_loop::Gathered{scattered.data()});
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            expect_same_point<D>(wall_point<D>(walls, scattered[l]), batch, l);
        }
        const auto one = load_wall_point<D, Real>(packed, static_cast<ParticleIndex>(first));
        const auto expected = wall_point<D>(walls, first);
        EXPECT_EQ(one.position, expected.position);
        EXPECT_EQ(one.tangent, expected.tangent);
        EXPECT_EQ(one.spacing, expected.spacing);
        EXPECT_EQ(one.acting, expected.acting);
    }
}

TEST(PackedWalls, RowsHoldEveryFieldIn2d) {
    check_rows_hold_every_field<2>();
}

TEST(PackedWalls, RowsHoldEveryFieldIn3d) {
    check_rows_hold_every_field<3>();
}

TEST(PackedWalls, AnImageIsShiftedByTheEntrysShift) {
    const BoundaryParticles walls = distinct_walls(2, 4);
    PackedWalls<2> packed;
    packed.pack(walls);
    const std::array<Real, 2> shift{0.25, -0.5};
    const auto image = wall_image<2, Real>(packed, ParticleIndex{2}, shift);
    EXPECT_EQ(image.position[0], walls.x[0][2] + 0.25);
    EXPECT_EQ(image.position[1], walls.x[1][2] - 0.5);
    EXPECT_EQ(image.normal[0], walls.normal[0][2]);
}

} // namespace
} // namespace ecc
