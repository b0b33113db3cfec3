// fibre_mass = displaced_mortar (fibres/mortar_displacement.hpp): each fibre particle takes
// the place of the nearest remaining mortar particle, so that the fill keeps the lattice's
// particle count and mass; checked against a brute-force search and on the cases' lattice.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "fibre_test_support.hpp"
#include "fibres/mortar_displacement.hpp"

namespace {

using ecc::Kind;
using ecc::ParticleIndex;
using ecc::Particles;
using ecc::Real;
using ecc::testing::fibre_parameters;
using ecc::testing::MortarBox;

// The ids (indices before displacement) of the mortar particles a brute-force search keeps:
// for each fibre particle in order, the nearest mortar particle left (the lower index on a
// tie) is removed.
template <int D>
std::vector<ParticleIndex> kept_by_brute_force(const Particles& p, ParticleIndex first_fibre) {
    std::vector<bool> removed(first_fibre, false);
    for (ParticleIndex f = first_fibre; f < p.size(); ++f) {
        ParticleIndex best = std::numeric_limits<ParticleIndex>::max();
        Real best_r2 = std::numeric_limits<Real>::max();
        for (ParticleIndex a = 0; a < first_fibre; ++a) {
            Real r2 = 0;
            for (int d = 0; d < D; ++d) {
                r2 += (p.x[d][a] - p.x[d][f]) * (p.x[d][a] - p.x[d][f]);
            }
            if (p.kind[a] == Kind::mortar && !removed[a] && r2 < best_r2) {
                best = a;
                best_r2 = r2;
            }
        }
        removed[best] = true;
    }
    std::vector<ParticleIndex> kept;
    for (ParticleIndex a = 0; a < first_fibre; ++a) {
        if (!removed[a]) {
            kept.push_back(a);
        }
    }
    return kept;
}

template <int D>
void expect_brute_force_result(MortarBox<D> box, const char* count) {
    Particles& p = box.particles;
    const auto mortar = static_cast<ParticleIndex>(p.size());
    const Real lattice_mass = std::accumulate(p.mass.begin(), p.mass.end(), Real{0});
    const ecc::GeneratedFibres fibres = ecc::add_fibres<D>(
        p, fibre_parameters(D, {count, "fibre_mass=displaced_mortar"}), box.fill(7));
    ASSERT_GT(fibres.fibres, 0u);
    const std::size_t fibre_particles = p.size() - mortar;
    const std::vector<ParticleIndex> expected = kept_by_brute_force<D>(p, mortar);
    std::vector<Real> link_lengths;
    for (const ecc::FibreLink& l : p.links.all()) {
        link_lengths.push_back(l.rest_length);
    }

    EXPECT_EQ(ecc::displace_nearest_mortar<D>(p, mortar, box.dx), fibre_particles);

    ASSERT_EQ(p.size(), mortar); // the lattice's particle count, and nearly its mass
    const Real mass = std::accumulate(p.mass.begin(), p.mass.end(), Real{0});
    EXPECT_NEAR(mass, lattice_mass, 1e-3 * lattice_mass); // rho(z) differs by < 1e-3
    std::vector<ParticleIndex> kept;
    for (std::size_t a = 0; a < p.size() && p.kind[a] == Kind::mortar; ++a) {
        kept.push_back(a);
    }
    ASSERT_EQ(kept.size(), expected.size());
    const Particles lattice = MortarBox<D>(box.upper, box.dx).particles;
    for (std::size_t k = 0; k < kept.size(); ++k) { // the same particles, by position
        for (int d = 0; d < D; ++d) {
            ASSERT_EQ(p.x[d][k], lattice.x[d][expected[k]]) << "mortar particle " << k;
        }
        EXPECT_EQ(p.id[k], k);
    }
    // The fibres follow, their links remapped onto the same (now shifted) particles.
    ASSERT_EQ(p.links.size(), link_lengths.size());
    for (std::size_t k = 0; k < p.links.size(); ++k) {
        const ecc::FibreLink& l = p.links[k];
        EXPECT_EQ(p.kind[l.i], Kind::fibre);
        EXPECT_EQ(p.fibre_id[l.i], p.fibre_id[l.j]);
        Real r2 = 0;
        for (int d = 0; d < D; ++d) {
            r2 += (p.x[d][l.i] - p.x[d][l.j]) * (p.x[d][l.i] - p.x[d][l.j]);
        }
        EXPECT_NEAR(std::sqrt(r2), link_lengths[k], 1e-12);
    }
}

TEST(MortarDisplacement, RemovesTheNearestRemainingMortarAsABruteForceSearchDoes3D) {
    expect_brute_force_result(MortarBox<3>({0.048, 0.04, 0.04}, 0.004), "fibre_count=40");
}

TEST(MortarDisplacement, RemovesTheNearestRemainingMortarAsABruteForceSearchDoes2D) {
    expect_brute_force_result(MortarBox<2>({0.1, 0.06}, 0.002), "fibre_count=30");
}

// A fibre particle beyond the lattice's box (its cell clamped into the grid) still finds
// its nearest mortar particle; when the mortar runs out, the count says so.
TEST(MortarDisplacement, FindsMortarFromBeyondTheBoxAndStopsWhenItRunsOut) {
    Particles p(2);
    const Real mortar_at[][2] = {{0.0, 0.0}, {0.01, 0.0}, {0.02, 0.0}};
    for (const auto& x : mortar_at) {
        p.add(Kind::mortar, x, 1000, 0.1);
    }
    const Real fibre_at[][2] = {{0.5, 0.3}, {-0.2, 0.0}, {0.011, 0.0}, {0.0, 0.0}};
    for (const auto& x : fibre_at) {
        p.add(Kind::fibre, x, 1000, 0.1, 0);
    }
    EXPECT_EQ(ecc::displace_nearest_mortar<2>(p, 3, 0.01), 3u);
    ASSERT_EQ(p.size(), 4u); // the three mortar particles went, in the order 2, 0, 1
    EXPECT_EQ(std::count(p.kind.begin(), p.kind.end(), Kind::mortar), 0);
}

TEST(ParticlesErase, RefusesToCutAFibreLinkOrAMaskOfTheWrongLength) {
    Particles p(2);
    const Real x[2] = {0, 0};
    p.add(Kind::fibre, x, 1000, 0.1, 0);
    p.add(Kind::fibre, x, 1000, 0.1, 0);
    p.links.add(0, 1, 0.002);
    const std::vector<std::uint8_t> cut = {0, 1}, short_mask = {0};
    EXPECT_THROW(p.erase(cut), std::invalid_argument);
    EXPECT_THROW(p.erase(short_mask), std::invalid_argument);
    EXPECT_EQ(p.size(), 2u);
}

} // namespace
