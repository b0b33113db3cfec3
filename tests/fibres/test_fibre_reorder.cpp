// Particles::reorder (a neighbour re-sort) with fibres: every link keeps naming the same
// physical particles, and the link accelerations of each particle are bit for bit those
// before the re-sort.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "fibre_test_support.hpp"
#include "fibres/link_forces.hpp"

namespace {

using ecc::AlignedVector;
using ecc::ParticleIndex;
using ecc::Particles;
using ecc::Real;

struct LinkById {
    ParticleIndex i, j;
    Real rest_length;
    bool operator==(const LinkById&) const = default;
};

std::vector<LinkById> links_by_id(const Particles& p) {
    std::vector<LinkById> links;
    for (const ecc::FibreLink& l : p.links.all()) {
        links.push_back({p.id[l.i], p.id[l.j], l.rest_length});
    }
    return links;
}

// The link acceleration of each particle, indexed by its id.
std::vector<std::array<Real, 3>> accelerations_by_id(const Particles& p, Real axial_stiffness) {
    std::array<AlignedVector<Real>, 3> dv;
    for (auto& a : dv) {
        a.assign(p.size(), 0);
    }
    ecc::add_link_accelerations<3>(p, axial_stiffness, {&dv[0], &dv[1], &dv[2]});
    std::vector<std::array<Real, 3>> by_id(p.size());
    for (std::size_t a = 0; a < p.size(); ++a) {
        by_id[p.id[a]] = {dv[0][a], dv[1][a], dv[2][a]};
    }
    return by_id;
}

TEST(FibreReorder, LinksFollowTheirParticlesThroughAReSort) {
    ecc::testing::MortarBox<3> box({0.048, 0.048, 0.048}, 0.004);
    const ecc::FibreParameters parameters = ecc::testing::fibre_parameters(3, {"fibre_count=20"});
    ecc::add_fibres<3>(box.particles, parameters, box.fill(11));
    Particles& p = box.particles;
    // Stretch everything by 1 % about the origin, so that every link pulls.
    for (int d = 0; d < 3; ++d) {
        for (Real& x : p.x[d]) {
            x *= 1.01;
        }
    }
    const std::vector<LinkById> before = links_by_id(p);
    const auto accelerations_before = accelerations_by_id(p, parameters.axial_stiffness());

    std::vector<ParticleIndex> order(p.size());
    std::iota(order.begin(), order.end(), ParticleIndex{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(5));
    p.reorder(order);

    EXPECT_EQ(links_by_id(p), before);
    for (const ecc::FibreLink& l : p.links.all()) {
        EXPECT_EQ(p.kind[l.i], ecc::Kind::fibre);
        EXPECT_EQ(p.fibre_id[l.i], p.fibre_id[l.j]);
    }
    const auto accelerations_after = accelerations_by_id(p, parameters.axial_stiffness());
    ASSERT_EQ(accelerations_after.size(), accelerations_before.size());
    EXPECT_EQ(std::memcmp(accelerations_after.data(), accelerations_before.data(),
                          accelerations_before.size() * sizeof(accelerations_before[0])),
              0);
    const auto& last_end = accelerations_before.back(); // the end of the last fibre
    EXPECT_GT(std::abs(last_end[0]) + std::abs(last_end[1]) + std::abs(last_end[2]), 0.0);
}

} // namespace
