#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "fibre_test_support.hpp"
#include "fibres/fibre_statistics.hpp"

namespace {

using ecc::Kind;
using ecc::ParticleIndex;
using ecc::Particles;
using ecc::Real;

constexpr Real r0 = 0.002;

// Adds one fibre through `points` (3D), linked in order with rest length r0.
void add_fibre(Particles& p, std::int32_t fibre, const std::vector<std::array<Real, 3>>& points) {
    for (std::size_t k = 0; k < points.size(); ++k) {
        const auto a = p.add(Kind::fibre, points[k], 2065, 0.1, fibre);
        if (k > 0) {
            p.links.add(a - 1, a, r0);
        }
    }
}

TEST(FibreStatistics, StraightFibresAtTheirRestLengthHaveRatiosOne) {
    ecc::testing::MortarBox<3> box({0.048, 0.048, 0.048}, 0.004);
    ecc::add_fibres<3>(box.particles, ecc::testing::fibre_parameters(3, {"fibre_count=10"}),
                       box.fill(3));
    const ecc::FibreShapeReport report = ecc::fibre_shape_report(box.particles);
    ASSERT_EQ(report.statistics.fibres, 10u);
    for (std::size_t k = 0; k < 10; ++k) {
        EXPECT_EQ(report.fibres.fibre[k], static_cast<std::int32_t>(k));
        EXPECT_EQ(report.fibres.chains[k].points.size(), 7u);
        EXPECT_DOUBLE_EQ(report.fibres.chains[k].initial_length, 0.012);
        EXPECT_NEAR(report.shapes.per_fibre[k].bending_ratio, 1.0, 1e-12);
        EXPECT_NEAR(report.shapes.per_fibre[k].end_to_end_ratio, 1.0, 1e-12);
    }
    EXPECT_NEAR(report.statistics.bending_ratio_mean, 1.0, 1e-12);
    EXPECT_NEAR(report.statistics.bending_ratio_std, 0.0, 1e-12);
    EXPECT_NEAR(report.statistics.end_to_end_ratio_std, 0.0, 1e-12);
}

TEST(FibreStatistics, BentAndStretchedFibresGiveTheirRatiosMeansAndDeviations) {
    Particles p(3);
    // Fibre 4: bent at a right angle in the middle, links at rest: R_f = 1, end to end 1/sqrt 2.
    add_fibre(p, 4, {{0, 0, 0}, {r0, 0, 0}, {r0, r0, 0}});
    // Fibre 9: straight, stretched by 10 %: both ratios 1.1.
    add_fibre(p, 9, {{0, 0, 0.01}, {0, 0, 0.01 + 1.1 * r0}, {0, 0, 0.01 + 2.2 * r0}});
    const ecc::FibreShapeReport report = ecc::fibre_shape_report(p);
    ASSERT_EQ(report.statistics.fibres, 2u);
    EXPECT_EQ(report.fibres.fibre[0], 4);
    EXPECT_EQ(report.fibres.fibre[1], 9);
    const auto& s = report.statistics;
    EXPECT_NEAR(report.shapes.per_fibre[0].bending_ratio, 1.0, 1e-12);
    EXPECT_NEAR(report.shapes.per_fibre[0].end_to_end_ratio, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(report.shapes.per_fibre[1].bending_ratio, 1.1, 1e-12);
    EXPECT_NEAR(s.bending_ratio_mean, 1.05, 1e-12);
    EXPECT_NEAR(s.bending_ratio_std, 0.05, 1e-12);
    EXPECT_NEAR(s.end_to_end_ratio_mean, (std::sqrt(0.5) + 1.1) / 2, 1e-12);
    EXPECT_NEAR(s.end_to_end_ratio_std, (1.1 - std::sqrt(0.5)) / 2, 1e-12);

    const std::vector<Real> values = ecc::fibre_monitor_values(s);
    ASSERT_EQ(values.size(), ecc::fibre_monitor_columns().size());
    EXPECT_EQ(ecc::fibre_monitor_columns()[0], "fibre_bending_ratio_mean");
    EXPECT_EQ(values[0], s.bending_ratio_mean);
    EXPECT_EQ(values[3], s.end_to_end_ratio_std);

    const ecc::CsvTable table = ecc::fibre_shape_table(report);
    EXPECT_EQ(table.columns(), (std::vector<std::string>{"fibre", "particles", "bending_ratio",
                                                         "end_to_end_ratio"}));
    EXPECT_EQ(table.rows(), 2u);
    EXPECT_EQ(table.to_string().rfind("fibre,particles,bending_ratio,end_to_end_ratio\n4,3,", 0),
              0u)
        << table.to_string();
}

TEST(FibreStatistics, AreUnchangedByAReSort) {
    Particles p(3);
    add_fibre(p, 0, {{0, 0, 0}, {r0, 0, 0}, {r0, r0, 0}, {r0, r0, 1.2 * r0}});
    add_fibre(p, 1, {{0, 0, 0.01}, {0, 0.5 * r0, 0.01}, {0, 1.5 * r0, 0.01}});
    const ecc::FibreShapeReport before = ecc::fibre_shape_report(p);
    std::vector<ParticleIndex> order(p.size());
    std::iota(order.begin(), order.end(), ParticleIndex{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    p.reorder(order);
    const ecc::FibreShapeReport after = ecc::fibre_shape_report(p);
    ASSERT_EQ(after.statistics.fibres, 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(after.fibres.fibre[k], before.fibres.fibre[k]);
        EXPECT_NEAR(after.shapes.per_fibre[k].bending_ratio,
                    before.shapes.per_fibre[k].bending_ratio, 1e-15);
        EXPECT_NEAR(after.shapes.per_fibre[k].end_to_end_ratio,
                    before.shapes.per_fibre[k].end_to_end_ratio, 1e-15);
    }
}

TEST(FibreStatistics, TwoDimensionalFibresAreMeasuredInThePlane) {
    Particles p(2);
    for (int k = 0; k < 3; ++k) {
        const std::array<Real, 2> x{k * 1.05 * r0, 0.01};
        const auto a = p.add(Kind::fibre, x, 2065, 0.1, 0);
        if (k > 0) {
            p.links.add(a - 1, a, r0);
        }
    }
    const ecc::FibreShapeReport report = ecc::fibre_shape_report(p);
    EXPECT_NEAR(report.statistics.bending_ratio_mean, 1.05, 1e-12);
    EXPECT_NEAR(report.statistics.end_to_end_ratio_mean, 1.05, 1e-12);
}

TEST(FibreStatistics, NoFibresGiveZeros) {
    const ecc::FibreShapeReport report = ecc::fibre_shape_report(Particles(3));
    EXPECT_EQ(report.statistics.fibres, 0u);
    EXPECT_EQ(report.statistics.bending_ratio_mean, 0.0);
    EXPECT_EQ(report.statistics.bending_ratio_std, 0.0);
    EXPECT_EQ(ecc::fibre_shape_table(report).rows(), 0u);
}

TEST(FibreStatistics, ABranchedFibreIsRejected) {
    Particles p(3);
    add_fibre(p, 0, {{0, 0, 0}, {r0, 0, 0}, {2 * r0, 0, 0}});
    const std::array<Real, 3> branch{r0, r0, 0};
    const auto b = p.add(Kind::fibre, branch, 2065, 0.1, 0);
    p.links.add(1, b, r0);
    EXPECT_THROW(ecc::fibre_shape_report(p), std::invalid_argument);
}

} // namespace
