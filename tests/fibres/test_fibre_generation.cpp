#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/error.hpp"
#include "fibre_test_support.hpp"

namespace {

using ecc::FibreMass;
using ecc::GeneratedFibres;
using ecc::Kind;
using ecc::Particles;
using ecc::Real;
using ecc::testing::fibre_parameters;
using ecc::testing::MortarBox;

// 24 x 25 x 25 = 15000 mortar particles at dx = 4 mm: round(0.02 x 15000) = 300 fibres.
MortarBox<3> mortar_3d() {
    return MortarBox<3>({0.096, 0.1, 0.1}, 0.004);
}

// 50 x 30 = 1500 mortar particles at dx = 2 mm.
MortarBox<2> mortar_2d() {
    return MortarBox<2>({0.1, 0.06}, 0.002);
}

std::size_t count_kind(const Particles& p, Kind k) {
    return static_cast<std::size_t>(std::count(p.kind.begin(), p.kind.end(), k));
}

template <int D>
Real distance(const Particles& p, std::size_t a, std::size_t b) {
    Real r2 = 0;
    for (int d = 0; d < D; ++d) {
        r2 += (p.x[d][a] - p.x[d][b]) * (p.x[d][a] - p.x[d][b]);
    }
    return std::sqrt(r2);
}

// Every fibre particle inside the box (and `inside`), at least d_min from every mortar
// particle and every other fibre's particle; every fibre straight, its links (i, i+1, r0).
template <int D>
void expect_placement_rules(const Particles& p, const ecc::FibreParameters& parameters,
                            const ecc::FibreFillRegion<D>& region, Real d_min) {
    const Real r0 = parameters.rest_length();
    std::size_t checked = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] != Kind::fibre) {
            continue;
        }
        std::array<Real, D> x;
        for (int d = 0; d < D; ++d) {
            x[d] = p.x[d][a];
        }
        ASSERT_TRUE(region.contains(x)) << "fibre particle " << a;
        for (std::size_t b = 0; b < p.size(); ++b) {
            if (b != a && p.fibre_id[b] != p.fibre_id[a]) {
                ASSERT_GE(distance<D>(p, a, b), d_min) << a << " " << b;
            }
        }
        ++checked;
    }
    EXPECT_GT(checked, 0u);
    for (const ecc::FibreLink& link : p.links.all()) {
        EXPECT_EQ(link.j, link.i + 1);
        EXPECT_EQ(p.fibre_id[link.i], p.fibre_id[link.j]);
        EXPECT_EQ(link.rest_length, r0);
        EXPECT_NEAR(distance<D>(p, link.i, link.j), r0, 1e-14);
    }
}

TEST(FibreGeneration, ThreeDimensionalCountIsRoundedFromTheVolumeFraction) {
    MortarBox<3> box = mortar_3d();
    ASSERT_EQ(box.particles.size(), 15000u);
    const ecc::FibreParameters parameters = fibre_parameters(3);
    const GeneratedFibres g = ecc::add_fibres<3>(box.particles, parameters, box.fill(1));
    EXPECT_EQ(g.fibres, 300u);
    EXPECT_EQ(g.first_particle, 15000u);
    EXPECT_EQ(g.first_fibre_id, 0);
    EXPECT_GE(g.draws, 300u);
    EXPECT_EQ(count_kind(box.particles, Kind::fibre), 300u * 7);
    EXPECT_EQ(count_kind(box.particles, Kind::mortar), 15000u);
    EXPECT_EQ(box.particles.links.size(), 300u * 6);
    for (std::size_t a = g.first_particle; a < box.particles.size(); ++a) {
        EXPECT_EQ(box.particles.fibre_id[a], static_cast<std::int32_t>((a - 15000) / 7));
    }
}

TEST(FibreGeneration, TwoDimensionalCountIsTheGivenOne) {
    MortarBox<2> box = mortar_2d();
    const ecc::FibreParameters parameters = fibre_parameters(2, {"fibre_count=30"});
    const GeneratedFibres g = ecc::add_fibres<2>(box.particles, parameters, box.fill(1));
    EXPECT_EQ(g.fibres, 30u);
    EXPECT_EQ(count_kind(box.particles, Kind::fibre), 210u); // slump-mini-2d (cases.md)
    EXPECT_EQ(box.particles.links.size(), 180u);
}

TEST(FibreGeneration, FibreIdsContinueAfterTheFibresPresent) {
    MortarBox<2> box = mortar_2d();
    const ecc::FibreParameters parameters = fibre_parameters(2, {"fibre_count=5"});
    ecc::add_fibres<2>(box.particles, parameters, box.fill(1));
    const GeneratedFibres second = ecc::add_fibres<2>(box.particles, parameters, box.fill(2));
    EXPECT_EQ(second.first_fibre_id, 5);
    EXPECT_EQ(box.particles.fibre_id.back(), 9);
    expect_placement_rules<2>(box.particles, parameters, box.fill(0).region, 0.0005);
}

TEST(FibreGeneration, ThreeDimensionalFibresKeepThePlacementRules) {
    MortarBox<3> box = mortar_3d();
    const ecc::FibreParameters parameters = fibre_parameters(3);
    ecc::add_fibres<3>(box.particles, parameters, box.fill(7));
    expect_placement_rules<3>(box.particles, parameters, box.fill(0).region, 0.001);
}

TEST(FibreGeneration, TwoDimensionalFibresKeepThePlacementRulesAndTheInclination) {
    MortarBox<2> box = mortar_2d();
    const ecc::FibreParameters parameters = fibre_parameters(2, {"fibre_count=30"});
    ecc::add_fibres<2>(box.particles, parameters, box.fill(7));
    expect_placement_rules<2>(box.particles, parameters, box.fill(0).region, 0.0005);
    for (const ecc::FibreLink& link : box.particles.links.all()) {
        const Real dx = box.particles.x[0][link.j] - box.particles.x[0][link.i];
        const Real dz = box.particles.x[1][link.j] - box.particles.x[1][link.i];
        EXPECT_LE(std::abs(std::atan2(dz, dx)), std::numbers::pi / 6 + 1e-12);
    }
}

TEST(FibreGeneration, ANonBoxRegionKeepsEveryParticleInside) {
    MortarBox<3> box = mortar_3d();
    const ecc::FibreParameters parameters = fibre_parameters(3, {"fibre_count=100"});
    ecc::FibreFill<3> fill = box.fill(3);
    // A vertical cylinder of radius 40 mm about (48, 50) mm.
    fill.region.inside = [](const std::array<Real, 3>& x) {
        return std::hypot(x[0] - 0.048, x[1] - 0.05) <= 0.04;
    };
    ecc::add_fibres<3>(box.particles, parameters, fill);
    EXPECT_EQ(count_kind(box.particles, Kind::fibre), 700u);
    expect_placement_rules<3>(box.particles, parameters, fill.region, 0.001);
}

TEST(FibreGeneration, DensityIsTheMortarsAtThatHeightAndMassFollowsTheKey) {
    MortarBox<3> box = mortar_3d();
    const ecc::FibreParameters mortar_mass =
        fibre_parameters(3, {"fibre_count=20", "fibre_mass=mortar"});
    ecc::add_fibres<3>(box.particles, mortar_mass, box.fill(5));
    for (std::size_t a = 15000; a < box.particles.size(); ++a) {
        const Real rho = box.density(box.particles.x[2][a]);
        EXPECT_EQ(box.particles.rho[a], rho);
        EXPECT_EQ(box.particles.mass[a], rho * std::pow(0.004, 3)); // the lattice's rho dx^3
    }
    MortarBox<3> other = mortar_3d();
    const ecc::FibreParameters own = fibre_parameters(3, {"fibre_count=20"}); // the default
    ecc::add_fibres<3>(other.particles, own, other.fill(5));
    for (std::size_t a = 15000; a < other.particles.size(); ++a) {
        EXPECT_EQ(other.particles.mass[a], 2065 * own.fibre_particle_volume(3));
    }
}

template <class T>
bool same_bytes(const ecc::AlignedVector<T>& a, const ecc::AlignedVector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_particles(const Particles& a, const Particles& b) {
    bool same = a.size() == b.size() && a.links.size() == b.links.size();
    for (int d = 0; same && d < a.dimension(); ++d) {
        same = same_bytes(a.x[d], b.x[d]);
    }
    same = same && same_bytes(a.rho, b.rho) && same_bytes(a.mass, b.mass) &&
           same_bytes(a.fibre_id, b.fibre_id);
    for (std::size_t k = 0; same && k < a.links.size(); ++k) {
        same = a.links[k].i == b.links[k].i && a.links[k].j == b.links[k].j &&
               std::memcmp(&a.links[k].rest_length, &b.links[k].rest_length, sizeof(Real)) == 0;
    }
    return same;
}

TEST(FibreGeneration, TheSameSeedGivesTheSameFibresBitForBit) {
    const ecc::FibreParameters parameters = fibre_parameters(3);
    MortarBox<3> a = mortar_3d();
    MortarBox<3> b = mortar_3d();
    MortarBox<3> c = mortar_3d();
    const GeneratedFibres ga = ecc::add_fibres<3>(a.particles, parameters, a.fill(42));
    const GeneratedFibres gb = ecc::add_fibres<3>(b.particles, parameters, b.fill(42));
    ecc::add_fibres<3>(c.particles, parameters, c.fill(43));
    EXPECT_EQ(ga.draws, gb.draws);
    EXPECT_TRUE(same_particles(a.particles, b.particles));
    EXPECT_FALSE(same_particles(a.particles, c.particles));
    // Different fibres, not a shifted copy: the first fibre's centre moved.
    EXPECT_NE(a.particles.x[0][15003], c.particles.x[0][15003]);
}

TEST(FibreGeneration, TheFibresDoNotDependOnTheThreadCount) {
    const ecc::FibreParameters parameters = fibre_parameters(3);
    MortarBox<3> one = mortar_3d();
    MortarBox<3> two = mortar_3d();
    {
        const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
        ecc::add_fibres<3>(one.particles, parameters, one.fill(42));
    }
    {
        const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
        ecc::add_fibres<3>(two.particles, parameters, two.fill(42));
    }
    EXPECT_TRUE(same_particles(one.particles, two.particles));
}

TEST(FibreGeneration, TheUniformConversionIsExact) {
    std::mt19937_64 random(9);
    std::mt19937_64 copy(9);
    for (int k = 0; k < 1000; ++k) {
        const Real u = ecc::unit_uniform(random);
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        ASSERT_EQ(u, std::ldexp(static_cast<Real>(copy() >> 11), -53));
    }
}

TEST(FibreGeneration, AFillTooCrowdedNamesTheCountKey) {
    MortarBox<2> box = mortar_2d();
    const ecc::FibreParameters too_many =
        fibre_parameters(2, {"fibre_count=2000", "fibre_max_tries=200"});
    try {
        ecc::add_fibres<2>(box.particles, too_many, box.fill(1));
        FAIL() << "expected an InputError";
    } catch (const ecc::InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("fibre_count: ", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(FibreGeneration, ARegionSmallerThanAFibreNamesTheVolumeFraction) {
    // 10 mm across: a 12 mm fibre fits only steeply inclined, and psi_max = 10 deg forbids it.
    MortarBox<2> box({0.01, 0.01}, 0.002);
    const ecc::FibreParameters parameters =
        fibre_parameters(2, {"fibre_volume_fraction=0.2", "fibre_max_inclination=10"});
    try {
        ecc::add_fibres<2>(box.particles, parameters, box.fill(1));
        FAIL() << "expected an InputError";
    } catch (const ecc::InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("fibre_volume_fraction: only 0 of 5 fibres", 0), 0u) << message;
    }
}

TEST(FibreGeneration, NoFibresRequestedAddsNothing) {
    MortarBox<2> box = mortar_2d();
    const GeneratedFibres g =
        ecc::add_fibres<2>(box.particles, fibre_parameters(2, {"fibre_count=0"}), box.fill(1));
    EXPECT_EQ(g.fibres, 0u);
    EXPECT_EQ(g.draws, 0u);
    EXPECT_EQ(box.particles.size(), 1500u);
}

TEST(FibreGeneration, InvalidFillsAreRejected) {
    MortarBox<2> box = mortar_2d();
    ecc::FibreFill<2> no_density = box.fill(1);
    no_density.density = nullptr;
    EXPECT_THROW(ecc::add_fibres<2>(box.particles, fibre_parameters(2), no_density),
                 std::invalid_argument);
    ecc::FibreFill<2> empty = box.fill(1);
    empty.region.upper[0] = 0;
    EXPECT_THROW(ecc::add_fibres<2>(box.particles, fibre_parameters(2), empty),
                 std::invalid_argument);
}

} // namespace
