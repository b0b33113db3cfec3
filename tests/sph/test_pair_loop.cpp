// The pair loop's neighbour loads: the transposing load of packed rows and the gather
// give exactly the fields at the listed indices, in lane order.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sph/pair_loop.hpp"

namespace {

using ecc::ParticleIndex;
using ecc::Real;
namespace simd = ecc::simd;

std::vector<ParticleIndex> shuffled_indices(std::size_t n, unsigned seed) {
    std::vector<ParticleIndex> index(n);
    std::iota(index.begin(), index.end(), ParticleIndex{0});
    std::shuffle(index.begin(), index.end(), std::mt19937(seed));
    return index;
}

TEST(PairLoop, TransposedLoadGivesEveryColumnOfTheListedRows) {
    constexpr std::size_t rows = 50;
    ecc::AlignedVector<Real> table(8 * rows);
    for (std::size_t k = 0; k < table.size(); ++k) {
        table[k] = 0.5 + static_cast<Real>(k); // distinct values: row 8 i + column
    }
    const auto index = shuffled_indices(rows, 3);
    for (std::size_t start = 0; start + simd::lanes <= rows; start += simd::lanes) {
        simd::RealBatch columns[8];
        simd::load_transposed(table.data(), index.data() + start, columns);
        for (int column = 0; column < 8; ++column) {
            for (std::size_t l = 0; l < simd::lanes; ++l) {
                EXPECT_EQ(columns[column].get(l), table[8 * index[start + l] + column])
                    << "column " << column << ", lane " << l;
            }
        }
    }
}

TEST(PairLoop, GatherGivesTheFieldAtEachListedIndex) {
    constexpr std::size_t n = 40;
    std::vector<Real> field(n);
    for (std::size_t k = 0; k < n; ++k) {
        field[k] = 1.0 / (1.0 + static_cast<Real>(k));
    }
    const auto index = shuffled_indices(n, 8);
    for (std::size_t start = 0; start + simd::lanes <= n; start += simd::lanes) {
        const simd::RealBatch got = simd::gather(field.data(), index.data() + start);
        for (std::size_t l = 0; l < simd::lanes; ++l) {
            EXPECT_EQ(got.get(l), field[index[start + l]]);
        }
    }
}

TEST(PairLoop, PackedNeighboursHoldPositionVelocityDensityAndMass) {
    ecc::Particles p(3);
    for (int i = 0; i < 20; ++i) {
        const Real x[3] = {0.1 * i, 0.2 * i, 0.3 * i};
        p.add(ecc::Kind::mortar, x, 1000 + i, 0.5 + i);
        for (int d = 0; d < 3; ++d) {
            p.v[d][static_cast<std::size_t>(i)] = -x[d];
        }
    }
    ecc::pair_loop::PackedNeighbours<3> packed;
    packed.pack(p);
    const auto index = shuffled_indices(p.size(), 1);
    const auto batch = ecc::pair_loop::load_fields<simd::RealBatch>(
        packed, ecc::pair_loop::Gathered{index.data()});
    for (std::size_t l = 0; l < simd::lanes; ++l) {
        const ParticleIndex b = index[l];
        const auto one = ecc::pair_loop::load_fields<Real>(packed, b);
        for (int d = 0; d < 3; ++d) {
            EXPECT_EQ(one.x[d], p.x[d][b]);
            EXPECT_EQ(one.v[d], p.v[d][b]);
            EXPECT_EQ(batch.x[d].get(l), p.x[d][b]);
            EXPECT_EQ(batch.v[d].get(l), p.v[d][b]);
        }
        EXPECT_EQ(one.rho, p.rho[b]);
        EXPECT_EQ(one.mass, p.mass[b]);
        EXPECT_EQ(batch.rho.get(l), p.rho[b]);
        EXPECT_EQ(batch.mass.get(l), p.mass[b]);
    }
}

} // namespace
