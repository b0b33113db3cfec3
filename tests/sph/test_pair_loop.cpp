// The pair loop's neighbour loads: the transposing load of packed rows and the gather
// give exactly the fields at the listed indices, in lane order; the walk over a list
// visits every entry once and pads its last batch far away.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "neighbours/neighbour_list.hpp"
#include "sph/kernels.hpp"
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

// for_each_neighbour: every entry of a's list once, in order, with its shift; the lanes
// past the list's end (the padded last batch) at far_away, where the kernel is 0.
template <int D>
void expect_every_entry_once_and_padding_far(const std::array<bool, D>& periodic) {
    std::mt19937 random(4);
    std::uniform_real_distribution<Real> coordinate(0, 1);
    ecc::Particles p(D);
    for (int i = 0; i < 400; ++i) {
        std::array<Real, 3> x{};
        for (int d = 0; d < D; ++d) {
            x[d] = coordinate(random);
        }
        p.add(ecc::Kind::mortar, std::span<const Real>(x.data(), D), 1000, 1);
    }
    std::array<Real, D> lower{}, upper;
    upper.fill(1);
    ecc::CellGrid<D> grid(lower, upper, 0.2, 0.02, periodic);
    grid.build(p);
    ecc::NeighbourList<D> list;
    list.build(grid, grid, 0.22);
    std::size_t padded = 0;
    for (ParticleIndex a = 0; a < list.owner_count(); ++a) {
        std::size_t k = list.start(a);
        ecc::pair_loop::for_each_neighbour(
            list, a, [&](const ecc::pair_loop::Gathered& b, const auto& shift) {
                for (std::size_t l = 0; l < simd::lanes; ++l) {
                    std::array<Real, D> s;
                    for (int d = 0; d < D; ++d) {
                        s[d] = simd::RealBatch(shift[d]).get(l);
                    }
                    if (k < list.start(a + 1)) {
                        EXPECT_EQ(b[l], list.indices()[k]);
                        for (int d = 0; d < D; ++d) {
                            EXPECT_EQ(s[d], list.has_shifts() ? list.shifts(d)[k] : 0);
                        }
                        ++k;
                    } else {
                        EXPECT_EQ(b[l], list.indices()[list.start(a + 1) - 1]);
                        for (int d = 0; d < D; ++d) {
                            EXPECT_EQ(s[d], ecc::pair_loop::far_away);
                        }
                        ++padded;
                    }
                }
            });
        EXPECT_EQ(k, list.start(a + 1)) << "particle " << a;
    }
    EXPECT_GT(padded, 0u); // the case was exercised
    const ecc::CubicSplineKernel<D> w(0.1);
    EXPECT_EQ(w.value(ecc::pair_loop::far_away), 0);
    EXPECT_EQ(w.gradient_factor(ecc::pair_loop::far_away), 0);
}

TEST(PairLoop, ForEachNeighbourVisitsEveryEntryOnceAndPadsTheLastBatchFarAway) {
    expect_every_entry_once_and_padding_far<2>({false, false});
    expect_every_entry_once_and_padding_far<3>({true, false, false});
}
