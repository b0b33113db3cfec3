// write_particle_snapshot and the fibre polylines, read back by tests/io/read_vtu.py.
#include <algorithm>
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "io/particle_snapshot.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

using test::bits;
using test::vtu_array;

// Particle i of a fibre at (x, 0, 0); links join consecutive particles.
void add_straight_fibre(Particles& particles, std::int32_t fibre, std::span<const Real> xs) {
    ParticleIndex previous = 0;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const std::array<Real, 3> position{xs[k], 0.0, 0.0};
        const ParticleIndex i = particles.add(
            Kind::fibre, std::span(position).first(particles.dimension()), 1500.0, 1e-6, fibre);
        if (k > 0) {
            particles.links.add(previous, i, 0.001);
        }
        previous = i;
    }
}

TEST(ParticleSnapshot, WritesEveryFieldAndOnePolylinePerFibre) {
    Particles particles(3);
    const std::array<Real, 3> mortar_at{0.5, 0.25, 0.125};
    const std::array<Real, 3> wall_at{-0.1, 0.0, 0.3};
    particles.add(Kind::mortar, mortar_at, 2100.0, 2e-6);               // 0
    add_straight_fibre(particles, 7, std::vector<Real>{0.1, 0.2, 0.3}); // 1, 2, 3
    particles.add(Kind::boundary, wall_at, 2000.0, 3e-6);               // 4
    particles.p[0] = 101.5;
    particles.v[2][3] = -0.0625;
    const std::vector<Real> mu_eff{10.0, 20.0, 30.0, 40.0, 0.1};

    const test::TempDir dir;
    write_particle_snapshot(dir / "particles.vtu", particles, {{"mu_eff", mu_eff}});
    const nlohmann::json vtu = test::read_vtu(dir / "particles.vtu");

    EXPECT_EQ(vtu.at("NumberOfPoints"), 5);
    EXPECT_EQ(vtu.at("NumberOfCells"), 3); // the fibre, and vertices for particles 0 and 4
    EXPECT_EQ(vtu_array(vtu, "type").at("values"), (std::vector<int>{0, 1, 1, 1, 2}));
    EXPECT_EQ(vtu_array(vtu, "fibre_id").at("values"), (std::vector<int>{-1, 7, 7, 7, -1}));
    EXPECT_EQ(vtu_array(vtu, "pressure").at("values")[0].get<double>(), 101.5);
    EXPECT_EQ(vtu_array(vtu, "density").at("values")[4].get<double>(), 2000.0);
    EXPECT_EQ(vtu_array(vtu, "velocity").at("components"), 3);
    EXPECT_EQ(bits(vtu_array(vtu, "velocity").at("values")[3 * 3 + 2].get<double>()),
              bits(-0.0625));
    EXPECT_EQ(vtu_array(vtu, "mu_eff").at("values")[4].get<double>(), 0.1);
    EXPECT_EQ(vtu_array(vtu, "Points").at("values")[2].get<double>(), 0.125);
    EXPECT_EQ(vtu_array(vtu, "connectivity").at("values"), (std::vector<int>{1, 2, 3, 0, 4}));
    EXPECT_EQ(vtu_array(vtu, "types").at("values"), (std::vector<int>{4, 1, 1}));
}

TEST(ParticleSnapshot, TwoDimensionalParticlesHaveZeroZ) {
    Particles particles(2);
    const std::array<Real, 2> at{0.25, 0.75};
    particles.add(Kind::mortar, at, 2100.0, 2e-6);
    particles.v[0][0] = 0.5;

    const VtuSnapshot snapshot = make_particle_snapshot(particles);
    const test::TempDir dir;
    snapshot.write(dir / "plane.vtu");
    const nlohmann::json vtu = test::read_vtu(dir / "plane.vtu");
    EXPECT_EQ(vtu_array(vtu, "Points").at("values"), (std::vector<double>{0.25, 0.75, 0.0}));
    EXPECT_EQ(vtu_array(vtu, "velocity").at("values"), (std::vector<double>{0.5, 0.0, 0.0}));
}

TEST(FibrePolylines, FollowTheLinksAfterReorder) {
    Particles particles(2);
    add_straight_fibre(particles, 0, std::vector<Real>{0.0, 0.1, 0.2, 0.3});
    add_straight_fibre(particles, 1, std::vector<Real>{1.0, 1.1});
    // Shuffle the storage order: the chain must still run along the fibre.
    const std::vector<ParticleIndex> order{5, 2, 0, 4, 3, 1};
    particles.reorder(order);

    const auto polylines = fibre_polylines(particles);
    ASSERT_EQ(polylines.size(), 2u);
    std::vector<Real> along;
    for (const ParticleIndex i : polylines[0]) {
        along.push_back(particles.x[0][i]);
    }
    if (along.front() > along.back()) {
        std::reverse(along.begin(), along.end());
    }
    EXPECT_EQ(along, (std::vector<Real>{0.0, 0.1, 0.2, 0.3}));
    ASSERT_EQ(polylines[1].size(), 2u);
    EXPECT_EQ(particles.fibre_id[polylines[1][0]], 1);
}

TEST(FibrePolylines, LinksThatAreNotOneChainGiveOneSegmentEach) {
    Particles particles(2);
    const std::array<Real, 2> at{0.0, 0.0};
    for (int k = 0; k < 4; ++k) {
        particles.add(Kind::fibre, at, 1500.0, 1e-6, 3);
    }
    // A star: particle 0 linked to 1, 2 and 3.
    particles.links.add(0, 1, 0.001);
    particles.links.add(0, 2, 0.001);
    particles.links.add(0, 3, 0.001);

    const auto polylines = fibre_polylines(particles);
    EXPECT_EQ(polylines, (std::vector<std::vector<ParticleIndex>>{{0, 1}, {0, 2}, {0, 3}}));
}

TEST(FibrePolylines, ParticlesWithoutLinksAreVertices) {
    Particles particles(2);
    const std::array<Real, 2> at{0.0, 0.0};
    particles.add(Kind::fibre, at, 1500.0, 1e-6, 0);
    EXPECT_TRUE(fibre_polylines(particles).empty());
    EXPECT_EQ(make_particle_snapshot(particles).cell_count(), 1u);
}

} // namespace
} // namespace ecc
