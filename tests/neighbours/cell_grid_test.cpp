#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "neighbours/cell_grid.hpp"

namespace {

using ecc::CellGrid;
using ecc::ParticleIndex;
using ecc::Particles;
using ecc::Real;

// Each particle carries its creation index in a run-time field, so that pairs can be
// compared across re-sorts.
constexpr const char* id_field = "test_id";
using IdPair = std::pair<std::uint32_t, std::uint32_t>;

template <int Dim>
using Point = std::array<Real, Dim>;

template <int Dim>
Particles make_particles(const std::vector<Point<Dim>>& positions) {
    Particles particles(Dim);
    for (const auto& position : positions) {
        particles.add(ecc::Kind::mortar, position, 1000, 1);
    }
    auto& id = particles.add_real_field(id_field);
    for (std::size_t i = 0; i < id.size(); ++i) {
        id[i] = static_cast<Real>(i);
    }
    return particles;
}

template <int Dim>
Real distance_squared(const Particles& particles, std::size_t a, std::size_t b) {
    Real s = 0;
    for (int d = 0; d < Dim; ++d) {
        const Real dx = particles.x[d][a] - particles.x[d][b];
        s += dx * dx;
    }
    return s;
}

std::uint32_t id_of(Particles& particles, std::size_t a) {
    return static_cast<std::uint32_t>((*particles.find_real_field(id_field))[a]);
}

// Every ordered pair (a, b), a != b, within the support: O(N^2).
template <int Dim>
std::vector<IdPair> brute_force_pairs(Particles& particles, Real support) {
    std::vector<IdPair> pairs;
    for (std::size_t a = 0; a < particles.size(); ++a) {
        for (std::size_t b = 0; b < particles.size(); ++b) {
            if (a != b && distance_squared<Dim>(particles, a, b) <= support * support) {
                pairs.emplace_back(id_of(particles, a), id_of(particles, b));
            }
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

// The same pairs found through the neighbour ranges of every cell; duplicates are kept,
// so a particle reached through two ranges would show. Also checks the ranges' shape.
template <int Dim>
std::vector<IdPair> grid_pairs(const CellGrid<Dim>& grid, Particles& particles) {
    const Real support = grid.support();
    std::vector<IdPair> pairs;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
        const auto ranges = grid.neighbour_ranges(c);
        std::size_t k = 0;
        grid.for_each_neighbour_range(c, [&](ParticleIndex begin, ParticleIndex end, const auto&) {
            EXPECT_LT(begin, end);
            EXPECT_LE(end, particles.size());
            if (k > 0) {
                EXPECT_LT(ranges[k - 1].end, begin) << "ranges not merged or not increasing";
            }
            EXPECT_EQ(ranges[k].begin, begin);
            EXPECT_EQ(ranges[k].end, end);
            ++k;
        });
        EXPECT_EQ(k, ranges.size());
        const auto own = grid.particle_range(c);
        for (ParticleIndex a = own.begin; a != own.end; ++a) {
            for (const auto& range : ranges) {
                for (ParticleIndex b = range.begin; b != range.end; ++b) {
                    if (a != b && distance_squared<Dim>(particles, a, b) <= support * support) {
                        pairs.emplace_back(id_of(particles, a), id_of(particles, b));
                    }
                }
            }
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

// After a build the particles are sorted by cell and each sits in the cell of its
// position.
template <int Dim>
void expect_sorted_by_cell(const CellGrid<Dim>& grid, const Particles& particles) {
    ASSERT_EQ(grid.cell_start().size(), grid.cell_count() + 1);
    ASSERT_EQ(grid.cell_start().back(), particles.size());
    for (std::size_t a = 0; a < particles.size(); ++a) {
        Point<Dim> position;
        for (int d = 0; d < Dim; ++d) {
            position[d] = particles.x[d][a];
        }
        const auto cell = grid.cell_of(static_cast<ParticleIndex>(a));
        ASSERT_EQ(grid.cell_containing(position), cell);
        const auto range = grid.particle_range(cell);
        ASSERT_TRUE(range.begin <= a && a < range.end);
    }
}

template <int Dim>
void move_every_particle(Particles& particles, Real largest_step, std::mt19937& random) {
    std::normal_distribution<Real> gauss;
    std::uniform_real_distribution<Real> fraction(0, 1);
    for (std::size_t a = 0; a < particles.size(); ++a) {
        Point<Dim> direction;
        Real norm = 0;
        for (auto& c : direction) {
            c = gauss(random);
            norm += c * c;
        }
        const Real step = largest_step * fraction(random) / std::sqrt(norm);
        for (int d = 0; d < Dim; ++d) {
            particles.x[d][a] += step * direction[d];
        }
    }
}

// The whole life of a grid on one particle set: build from creation order, move by
// less than skin / 2 (no rebuild needed, pairs still exact), re-sort, then a larger move.
template <int Dim>
void check_neighbour_search(const std::vector<Point<Dim>>& positions, const Point<Dim>& lower,
                            const Point<Dim>& upper, Real support, Real skin) {
    Particles particles = make_particles<Dim>(positions);
    const auto before = brute_force_pairs<Dim>(particles, support);
    ASSERT_FALSE(before.empty());

    CellGrid<Dim> grid(lower, upper, support, skin);
    EXPECT_TRUE(grid.needs_rebuild(particles));
    grid.build(particles);
    expect_sorted_by_cell(grid, particles);
    EXPECT_FALSE(grid.needs_rebuild(particles));
    EXPECT_EQ(grid_pairs(grid, particles), before);

    std::mt19937 random(17);
    move_every_particle<Dim>(particles, 0.499 * skin, random);
    EXPECT_FALSE(grid.needs_rebuild(particles));
    const auto moved = brute_force_pairs<Dim>(particles, support);
    EXPECT_NE(moved, before) << "the move should change some neighbour pairs";
    EXPECT_EQ(grid_pairs(grid, particles), moved);

    grid.build(particles);
    expect_sorted_by_cell(grid, particles);
    EXPECT_EQ(grid_pairs(grid, particles), moved);

    particles.x[0][particles.size() / 2] += 0.51 * skin;
    EXPECT_TRUE(grid.needs_rebuild(particles));
}

template <int Dim>
std::vector<Point<Dim>> random_positions(std::size_t n, const Point<Dim>& lower,
                                         const Point<Dim>& upper, unsigned seed) {
    std::mt19937 random(seed);
    std::vector<Point<Dim>> positions(n);
    for (auto& p : positions) {
        for (int d = 0; d < Dim; ++d) {
            p[d] = std::uniform_real_distribution<Real>(lower[d], upper[d])(random);
        }
    }
    return positions;
}

template <int Dim>
std::vector<Point<Dim>> lattice_positions(int per_axis, Real dx) {
    std::vector<Point<Dim>> positions;
    const int total = Dim == 2 ? per_axis * per_axis : per_axis * per_axis * per_axis;
    for (int i = 0; i < total; ++i) {
        Point<Dim> p;
        for (int d = 0, rest = i; d < Dim; ++d, rest /= per_axis) {
            p[d] = (rest % per_axis) * dx;
        }
        positions.push_back(p);
    }
    return positions;
}

// Unit box: particles exactly on the faces and corners, packed within 1e-3 of the faces,
// and some outside the box (clamped into the edge cells).
template <int Dim>
std::vector<Point<Dim>> near_wall_positions(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<Real> inside(0, 1), skin_of_wall(0, 1e-3), outside(0, 0.3);
    std::vector<Point<Dim>> positions;
    for (int corner = 0; corner < (1 << Dim); ++corner) {
        Point<Dim> p;
        for (int d = 0; d < Dim; ++d) {
            p[d] = (corner >> d) & 1;
        }
        positions.push_back(p);
    }
    for (int i = 0; i < 1500; ++i) {
        Point<Dim> p;
        for (auto& c : p) {
            c = inside(random);
        }
        const int axis = i % Dim;
        const bool high = (i / Dim) % 2 == 1;
        switch (i % 3) {
        case 0: // on the face
            p[axis] = high ? 1 : 0;
            break;
        case 1: // against the face
            p[axis] = high ? 1 - skin_of_wall(random) : skin_of_wall(random);
            break;
        default: // just outside, a few per face
            p[axis] = i % 9 == 2 ? (high ? 1 + outside(random) : -outside(random))
                                 : (high ? 1 - 0.05 * inside(random) : 0.05 * inside(random));
        }
        positions.push_back(p);
    }
    return positions;
}

TEST(CellGrid, RandomParticles2d) {
    const Point<2> lower{-1, 0.5}, upper{5.3, 4.7};
    check_neighbour_search<2>(random_positions<2>(2500, lower, upper, 1), lower, upper, 0.4,
                              ecc::default_neighbour_skin(0.4));
}

TEST(CellGrid, RandomParticles3d) {
    const Point<3> lower{0, 0, 0}, upper{6.3, 5.1, 4.7};
    check_neighbour_search<3>(random_positions<3>(3000, lower, upper, 2), lower, upper, 1.0,
                              ecc::default_neighbour_skin(1.0));
}

TEST(CellGrid, RandomParticlesWideSkin3d) {
    const Point<3> lower{0, 0, 0}, upper{4, 4, 4};
    check_neighbour_search<3>(random_positions<3>(2500, lower, upper, 3), lower, upper, 0.8,
                              0.3 * 0.8);
}

// h = 1.5 dx: the support 3 dx is met exactly by lattice pairs.
TEST(CellGrid, Lattice2d) {
    const Real dx = 0.1;
    check_neighbour_search<2>(lattice_positions<2>(50, dx), {0, 0}, {49 * dx, 49 * dx}, 3 * dx,
                              ecc::default_neighbour_skin(3 * dx));
}

TEST(CellGrid, Lattice3d) {
    const Real dx = 0.1;
    check_neighbour_search<3>(lattice_positions<3>(14, dx), {0, 0, 0}, {13 * dx, 13 * dx, 13 * dx},
                              3 * dx, ecc::default_neighbour_skin(3 * dx));
}

TEST(CellGrid, NearWalls2d) {
    check_neighbour_search<2>(near_wall_positions<2>(4), {0, 0}, {1, 1}, 0.1,
                              ecc::default_neighbour_skin(0.1));
}

TEST(CellGrid, NearWalls3d) {
    check_neighbour_search<3>(near_wall_positions<3>(5), {0, 0, 0}, {1, 1, 1}, 0.25,
                              ecc::default_neighbour_skin(0.25));
}

// A box smaller than one cell: a single cell holds everything.
TEST(CellGrid, SingleCell) {
    const Point<3> lower{0, 0, 0}, upper{0.5, 0.5, 0.5};
    check_neighbour_search<3>(random_positions<3>(300, lower, upper, 6), lower, upper, 0.6, 0.1);
}

TEST(CellGrid, CellsAreNumberedInMortonOrder) {
    const CellGrid<2> grid({0, 0}, {3, 2}, 0.9, 0.1); // 3 x 2 cells of edge 1
    ASSERT_EQ(grid.cell_count(), 6u);
    // z-order: (0,0) (1,0) (0,1) (1,1) (2,0) (2,1)
    const std::array<Point<2>, 6> centres{
        {{0.5, 0.5}, {1.5, 0.5}, {0.5, 1.5}, {1.5, 1.5}, {2.5, 0.5}, {2.5, 1.5}}};
    for (std::size_t c = 0; c < centres.size(); ++c) {
        EXPECT_EQ(grid.cell_containing(centres[c]), c);
    }
    // Clamping: outside and non-finite positions land in edge cells.
    EXPECT_EQ(grid.cell_containing({-7, 10}), 2u);
    EXPECT_EQ(grid.cell_containing({3, 2}), 5u);
    EXPECT_EQ(grid.cell_containing({NAN, 0.5}), 0u);
}

TEST(CellGrid, SamePermutationWithOneAndTwoThreads) {
    const Point<3> lower{0, 0, 0}, upper{10, 10, 10};
    // Several sort blocks.
    const auto positions =
        random_positions<3>(3 * ecc::counting_sort_min_block + 123, lower, upper, 8);
    std::vector<ParticleIndex> order[2];
    std::vector<Real> x[2];
    for (int threads = 1; threads <= 2; ++threads) {
        Particles particles = make_particles<3>(positions);
        CellGrid<3> grid(lower, upper, 0.5, 0.05);
        tbb::task_arena arena(threads);
        arena.execute([&] { grid.build(particles); });
        order[threads - 1].assign(grid.last_order().begin(), grid.last_order().end());
        x[threads - 1].assign(particles.x[0].begin(), particles.x[0].end());
    }
    EXPECT_EQ(order[0], order[1]);
    EXPECT_EQ(x[0], x[1]);
}

TEST(CellGrid, NeedsRebuildWhenTheParticleCountChanges) {
    Particles particles = make_particles<2>(random_positions<2>(100, {0, 0}, {1, 1}, 9));
    CellGrid<2> grid({0, 0}, {1, 1}, 0.1, 0.01);
    grid.build(particles);
    EXPECT_FALSE(grid.needs_rebuild(particles));
    particles.add(ecc::Kind::mortar, std::array<Real, 2>{0.5, 0.5}, 1000, 1);
    EXPECT_TRUE(grid.needs_rebuild(particles));
}

TEST(CellGrid, NeedsRebuildForANonFinitePosition) {
    Particles particles = make_particles<2>(random_positions<2>(100, {0, 0}, {1, 1}, 10));
    CellGrid<2> grid({0, 0}, {1, 1}, 0.1, 0.01);
    grid.build(particles);
    particles.x[1][42] = NAN;
    EXPECT_TRUE(grid.needs_rebuild(particles));
}

TEST(CellGrid, RejectsBadArguments) {
    using G = CellGrid<2>;
    EXPECT_THROW(G({0, 0}, {1, 1}, 0, 0.1), std::invalid_argument);
    EXPECT_THROW(G({0, 0}, {1, 1}, 0.1, -0.1), std::invalid_argument);
    EXPECT_THROW(G({0, 0}, {-1, 1}, 0.1, 0), std::invalid_argument);
    EXPECT_THROW(G({0, 0}, {1e9, 1e9}, 1e-3, 0), std::invalid_argument);
    Particles particles3(3);
    G grid({0, 0}, {1, 1}, 0.1, 0);
    EXPECT_THROW(grid.build(particles3), std::invalid_argument);
}

} // namespace

namespace {

// Periodic axes: every pair within the support of the minimum image is found exactly once,
// through the range whose shift makes x_b + shift that image.
template <int Dim>
void expect_periodic_pairs(const std::array<bool, Dim>& periodic) {
    std::mt19937 random(7);
    std::uniform_real_distribution<Real> coordinate(0, 1);
    std::vector<Point<Dim>> positions(600);
    for (auto& p : positions) {
        for (auto& c : p) {
            c = coordinate(random);
        }
    }
    Particles particles = make_particles<Dim>(positions);
    Point<Dim> lower{}, upper;
    upper.fill(1);
    const Real support = 0.2; // 4 cells per axis of edge 0.25 (periodic) or 0.21
    CellGrid<Dim> grid(lower, upper, support, 0.01, periodic);
    grid.build(particles);

    auto image_distance_squared = [&](std::size_t a, std::size_t b) {
        Real s = 0;
        for (int d = 0; d < Dim; ++d) {
            Real dx = particles.x[d][a] - particles.x[d][b];
            if (periodic[d]) {
                dx -= std::round(dx); // period 1
            }
            s += dx * dx;
        }
        return s;
    };
    std::vector<IdPair> expected;
    for (std::size_t a = 0; a < particles.size(); ++a) {
        for (std::size_t b = 0; b < particles.size(); ++b) {
            if (a != b && image_distance_squared(a, b) <= support * support) {
                expected.emplace_back(id_of(particles, a), id_of(particles, b));
            }
        }
    }
    std::sort(expected.begin(), expected.end());

    std::vector<IdPair> found;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
        const auto own = grid.particle_range(c);
        grid.for_each_neighbour_range(
            c, [&](ParticleIndex begin, ParticleIndex end, const Point<Dim>& shift) {
                for (ParticleIndex a = own.begin; a != own.end; ++a) {
                    for (ParticleIndex b = begin; b != end; ++b) {
                        Real s = 0;
                        for (int d = 0; d < Dim; ++d) {
                            const Real dx = particles.x[d][a] - (particles.x[d][b] + shift[d]);
                            s += dx * dx;
                        }
                        if (a != b && s <= support * support) {
                            found.emplace_back(id_of(particles, a), id_of(particles, b));
                        }
                    }
                }
            });
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected);
}

TEST(CellGridPeriodic, FindsEveryMinimumImagePairOnceIn2D) {
    expect_periodic_pairs<2>({true, false});
    expect_periodic_pairs<2>({true, true});
}

TEST(CellGridPeriodic, FindsEveryMinimumImagePairOnceIn3D) {
    expect_periodic_pairs<3>({true, false, false});
    expect_periodic_pairs<3>({true, true, true});
}

TEST(CellGridPeriodic, RefusesAPeriodShorterThanThreeCells) {
    EXPECT_THROW(CellGrid<2>({0, 0}, {0.5, 1}, 0.2, 0.01, {true, false}), std::invalid_argument);
    EXPECT_NO_THROW(CellGrid<2>({0, 0}, {0.5, 1}, 0.2, 0.01, {false, true}));
}

} // namespace
