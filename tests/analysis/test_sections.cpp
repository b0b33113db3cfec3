// Sections analysis on synthetic frozen specimens with known answers (bridging.md section 1).
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/fibre_layers.hpp"
#include "analysis/fibre_shape.hpp"
#include "analysis/section_crossings.hpp"
#include "analysis/sections.hpp"
#include "bridging/population.hpp"
#include "bridging/section_law.hpp"

namespace {

using namespace ecc::analysis;
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double mm = 1e-3;

// A straight chain of `points` particles from x0 to x1 at angle alpha to x, in the x-y plane.
FibreChain straight(double x0, double x1, double alpha, int points) {
    FibreChain f;
    const Vector3d start(x0, 2 * mm, 5 * mm);
    const Vector3d end(x1, 2 * mm + (x1 - x0) * std::tan(alpha), 5 * mm);
    for (int k = 0; k < points; ++k) {
        f.points.push_back(start + (end - start) * (static_cast<double>(k) / (points - 1)));
    }
    f.initial_length = (end - start).norm();
    return f;
}

SpecimenBox box_20x10x10() {
    SpecimenBox box;
    box.lo = Vector3d(0, 0, 0);
    box.hi = Vector3d(20 * mm, 10 * mm, 10 * mm);
    return box;
}

TEST(Sections, PlanesSitMidSlice) {
    const std::vector<double> x = section_positions(0.0, 0.34, 2 * mm);
    ASSERT_EQ(x.size(), 170u);
    EXPECT_NEAR(x.front(), 1 * mm, 1e-15);
    EXPECT_NEAR(x.back(), 339 * mm, 1e-15);
}

// Three straight fibres: 0 deg over x 0.5-19.5 mm (crosses all 10 planes), 32 deg over
// 0.5-9.5 mm (planes 1, 3, 5, 7, 9 mm), 61 deg over 10.5-15.5 mm with a particle exactly on
// the 11 mm plane (counted once) - planes 11, 13, 15 mm. Angles are exact to rounding (1e-12).
TEST(Sections, StraightFibresGiveExactAnglesCountsAndOrientation) {
    const std::vector<FibreChain> fibres{straight(0.5 * mm, 19.5 * mm, 0.0, 39),
                                         straight(0.5 * mm, 9.5 * mm, 32 * deg, 21),
                                         straight(10.5 * mm, 15.5 * mm, 61 * deg, 21)};
    SectionsOptions options;
    const SpecimenSections s = analyse_geometry(fibres, box_20x10x10(), options);
    ASSERT_EQ(s.sections.size(), 10u);
    const std::size_t expected_counts[10] = {2, 2, 2, 2, 2, 2, 2, 2, 1, 1};
    for (std::size_t i = 0; i < 10; ++i) {
        const SectionResult& sec = s.sections[i];
        ASSERT_EQ(sec.count(), expected_counts[i]) << "x = " << sec.x;
        EXPECT_NEAR(sec.angles[0], 0.0, 1e-12);
        const double second = i < 5 ? 32 * deg : 61 * deg;
        const double theta = i < 8 ? (1.0 + std::cos(second)) / 2.0 : 1.0;
        if (sec.count() == 2) {
            EXPECT_NEAR(sec.angles[1], second, 1e-12);
        }
        EXPECT_NEAR(sec.orientation_factor, theta, 1e-12);
        // n_f,i = R_f theta_i (A / A_f) V_f; straight fibres at their initial length: R_f = 1.
        const double af = pi * 0.039e-3 * 0.039e-3 / 4.0;
        EXPECT_NEAR(sec.theoretical_count, theta * (1e-4 / af) * 0.02, 1e-9);
        // 5 deg bins: 0 deg in bin 0, 32 deg in bin 6, 61 deg in bin 12.
        EXPECT_EQ(sec.histogram[0], 1u);
        if (sec.count() == 2) {
            EXPECT_EQ(sec.histogram[i < 5 ? 6 : 12], 1u);
        }
    }
    EXPECT_NEAR(s.shapes.mean_bending_ratio, 1.0, 1e-12);
    EXPECT_NEAR(s.shapes.mean_end_to_end_ratio, 1.0, 1e-12);
}

// A V-shaped fibre (0,0,0) -> (3,4,0) -> (6,0,0) mm: contour 10 mm, ends 6 mm apart.
// With initial length 10 mm: R_f = 1, end-to-end 0.6; with links stretched to 10.2 mm of
// contour over a 10 mm initial length: R_f = 1.02. A quarter circle of radius R in N equal
// chords: contour 2 N R sin(pi / 4N), ends sqrt(2) R apart.
TEST(FibreShape, BentFibresGiveTheirExactRatios) {
    FibreChain v;
    v.points = {Vector3d(0, 0, 0), Vector3d(3 * mm, 4 * mm, 0), Vector3d(6 * mm, 0, 0)};
    v.initial_length = 10 * mm;
    EXPECT_NEAR(fibre_shape(v).bending_ratio, 1.0, 1e-14);
    EXPECT_NEAR(fibre_shape(v).end_to_end_ratio, 0.6, 1e-14);
    FibreChain stretched = v;
    for (Vector3d& p : stretched.points) {
        p *= 1.02;
    }
    EXPECT_NEAR(fibre_shape(stretched).bending_ratio, 1.02, 1e-14);

    FibreChain arc;
    const double r = 4 * mm;
    const int n = 12;
    for (int k = 0; k <= n; ++k) {
        const double phi = pi / 2 * k / n;
        arc.points.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
    }
    arc.initial_length = pi / 2 * r;
    const FibreShape shape = fibre_shape(arc);
    EXPECT_NEAR(shape.bending_ratio, 2.0 * n * r * std::sin(pi / (4.0 * n)) / arc.initial_length,
                1e-14);
    EXPECT_NEAR(shape.end_to_end_ratio, std::sqrt(2.0) * r / arc.initial_length, 1e-14);
    const std::vector<FibreChain> both{v, arc};
    EXPECT_NEAR(fibre_shapes(both).mean_end_to_end_ratio, (0.6 + shape.end_to_end_ratio) / 2.0,
                1e-14);
}

// Layers every 4 mm over 18 mm: 5 layers, the top one 2 mm thick. Particles at known
// heights give exact ratios; random particles (some outside the box) sum to 1 to rounding.
TEST(FibreLayers, RatiosAreExactAndSumToOne) {
    FibreChain known;
    for (const double z : {1.0, 3.0, 5.0, 17.5, 18.0, 19.0}) { // 18.0 and 19.0: top layer
        known.points.emplace_back(0.0, 0.0, z * mm);
    }
    known.initial_length = 1.0;
    const std::vector<FibreChain> one{known};
    const std::vector<FibreLayer> layers = fibre_layers(one, 0.0, 18 * mm, 4 * mm);
    ASSERT_EQ(layers.size(), 5u);
    EXPECT_NEAR(layers[4].z_hi - layers[4].z_lo, 2 * mm, 1e-15);
    EXPECT_EQ(layers[0].fibre_ratio, 2.0 / 6.0);
    EXPECT_EQ(layers[1].fibre_ratio, 1.0 / 6.0);
    EXPECT_EQ(layers[4].fibre_ratio, 3.0 / 6.0);

    std::mt19937 rng(7);
    std::uniform_real_distribution<double> z(-1 * mm, 19 * mm);
    std::vector<FibreChain> random(50);
    for (FibreChain& f : random) {
        for (int k = 0; k < 20; ++k) {
            f.points.emplace_back(0.0, 0.0, z(rng));
        }
        f.initial_length = 1.0;
    }
    double sum = 0.0;
    for (const FibreLayer& layer : fibre_layers(random, 0.0, 18 * mm, 4 * mm)) {
        sum += layer.fibre_ratio;
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
}

// The section curve of a specimen: one 0 deg crossing at x = 19 mm stands for N_rep fibres,
// so sigma = N_rep * mean_over_Ls(F(delta; 0, L_s)) / A exactly (0 deg is a table node).
TEST(Sections, SectionCurveIsNRepTimesTheMeanFibreOverTheArea) {
    const std::vector<FibreChain> fibres{straight(0.5 * mm, 19.5 * mm, 0.0, 39),
                                         straight(0.5 * mm, 9.5 * mm, 32 * deg, 21)};
    SectionsOptions options;
    options.openings = ecc::bridging::uniform_openings(0.4e-3, 201);
    options.embedment_cells = 16;
    options.fibres_per_crossing = 6000.0;
    const SpecimenBox box = box_20x10x10();
    const SpecimenSections s = analyse_sections(fibres, box, options);
    const std::vector<double> mean =
        ecc::bridging::mean_over_embedment(options.material, 0.0, 16, options.openings);
    const SectionResult& last = s.sections.back();
    ASSERT_EQ(last.count(), 1u);
    for (std::size_t k = 0; k < mean.size(); ++k) {
        EXPECT_NEAR(last.stress[k], 6000.0 * mean[k] / 1e-4, 1e-9 * last.peak.stress);
    }
    EXPECT_GT(s.sections.front().peak.stress, last.peak.stress); // two fibres beat one
    // Default N_rep from the volumes.
    options.fibres_per_crossing.reset();
    const SpecimenSections d = analyse_geometry(fibres, box, options);
    EXPECT_NEAR(d.fibres_per_crossing,
                ecc::bridging::fibres_per_crossing(options.material, box.volume(), 2), 1e-12);
}

} // namespace
