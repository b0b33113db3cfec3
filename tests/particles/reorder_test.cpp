#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "particles/particles.hpp"

namespace {

using ecc::ParticleIndex;
using ecc::Particles;
using ecc::Real;

// Every field filled with distinct random values, a run-time field, and fibre links.
Particles random_particles(int dimension, std::size_t n, unsigned seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<Real> value(-1, 1);
    Particles particles(dimension);
    for (std::size_t i = 0; i < n; ++i) {
        const std::array<Real, 3> position{value(random), value(random), value(random)};
        const auto kind = static_cast<ecc::Kind>(i % 3);
        particles.add(kind, std::span(position.data(), dimension), 1000 + value(random),
                      value(random), kind == ecc::Kind::fibre ? static_cast<int>(i / 3) : -1);
    }
    for (int d = 0; d < dimension; ++d) {
        for (auto& v : particles.v[d]) {
            v = value(random);
        }
    }
    for (auto& p : particles.p) {
        p = value(random);
    }
    for (auto& e : particles.add_real_field("strain_rate")) {
        e = value(random);
    }
    for (std::size_t i = 1; i + 2 < n; i += 3) { // fibre particles 1, 4, 7, ...
        particles.links.add(static_cast<ParticleIndex>(i), static_cast<ParticleIndex>(i + 3),
                            value(random));
    }
    return particles;
}

std::vector<ParticleIndex> random_permutation(std::size_t n, unsigned seed) {
    std::vector<ParticleIndex> order(n);
    std::iota(order.begin(), order.end(), ParticleIndex{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    return order;
}

// Raw bytes of every field, in for_each_field order.
std::vector<std::vector<unsigned char>> field_bytes(Particles& particles) {
    std::vector<std::vector<unsigned char>> bytes;
    particles.for_each_field([&bytes](auto& field) {
        const auto* first = reinterpret_cast<const unsigned char*>(field.data());
        bytes.emplace_back(first, first + field.size() * sizeof(field[0]));
    });
    return bytes;
}

class Reorder : public testing::TestWithParam<int> {};

TEST_P(Reorder, PermutationThenInverseRestoresEveryFieldBitForBit) {
    const std::size_t n = 20000; // several parallel chunks
    Particles particles = random_particles(GetParam(), n, 1);
    const auto original = field_bytes(particles);
    std::vector<ecc::FibreLink> links(particles.links.all().begin(), particles.links.all().end());

    const auto order = random_permutation(n, 2);
    particles.reorder(order);
    EXPECT_NE(field_bytes(particles), original);
    // The inverse: the particle now at new was at order[new], so it goes back there.
    std::vector<ParticleIndex> inverse(n);
    for (std::size_t i = 0; i < n; ++i) {
        inverse[order[i]] = static_cast<ParticleIndex>(i);
    }
    particles.reorder(inverse);

    EXPECT_EQ(field_bytes(particles), original);
    ASSERT_EQ(particles.links.size(), links.size());
    for (std::size_t k = 0; k < links.size(); ++k) {
        EXPECT_EQ(particles.links[k].i, links[k].i);
        EXPECT_EQ(particles.links[k].j, links[k].j);
        EXPECT_EQ(particles.links[k].rest_length, links[k].rest_length);
    }
}

TEST_P(Reorder, MovesEachParticleToItsNewIndex) {
    const int dimension = GetParam();
    const std::size_t n = 5000;
    Particles particles = random_particles(dimension, n, 3);
    Particles before = particles;
    const auto order = random_permutation(n, 4);
    particles.reorder(order);
    const auto& field = *particles.find_real_field("strain_rate");
    const auto& field_before = *before.find_real_field("strain_rate");
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t old = order[i];
        for (int d = 0; d < dimension; ++d) {
            ASSERT_EQ(particles.x[d][i], before.x[d][old]);
            ASSERT_EQ(particles.v[d][i], before.v[d][old]);
        }
        ASSERT_EQ(particles.rho[i], before.rho[old]);
        ASSERT_EQ(particles.p[i], before.p[old]);
        ASSERT_EQ(particles.mass[i], before.mass[old]);
        ASSERT_EQ(particles.kind[i], before.kind[old]);
        ASSERT_EQ(particles.fibre_id[i], before.fibre_id[old]);
        ASSERT_EQ(field[i], field_before[old]);
    }
}

TEST_P(Reorder, LinksFollowTheirParticles) {
    const int dimension = GetParam();
    const std::size_t n = 3000;
    Particles particles = random_particles(dimension, n, 5);
    Particles before = particles;
    particles.reorder(random_permutation(n, 6));
    ASSERT_EQ(particles.links.size(), before.links.size());
    for (std::size_t k = 0; k < particles.links.size(); ++k) {
        const auto& now = particles.links[k];
        const auto& then = before.links[k];
        for (int d = 0; d < dimension; ++d) {
            EXPECT_EQ(particles.x[d][now.i], before.x[d][then.i]);
            EXPECT_EQ(particles.x[d][now.j], before.x[d][then.j]);
        }
        EXPECT_EQ(particles.fibre_id[now.i], before.fibre_id[then.i]);
        EXPECT_EQ(now.rest_length, then.rest_length);
    }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Reorder, testing::Values(2, 3));

TEST(ReorderErrors, RejectsAWrongLengthPermutation) {
    Particles particles = random_particles(3, 10, 7);
    const auto before = field_bytes(particles);
    EXPECT_THROW(particles.reorder(random_permutation(9, 8)), std::invalid_argument);
    EXPECT_THROW(particles.reorder(random_permutation(11, 8)), std::invalid_argument);
    EXPECT_EQ(field_bytes(particles), before);
}

} // namespace
