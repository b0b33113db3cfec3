// The casting cases' hand-over to the sections analysis (measure/specimen_sections.hpp):
// only the fibres wholly inside the specimen are analysed, 2D fibres are turned into the
// analysis's (x, z) plane, and the report lands in the directory given.
#include <cmath>
#include <filesystem>
#include <span>

#include <gtest/gtest.h>

#include "measure/specimen_sections.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

// A straight fibre of n particles r0 apart from `start` along `step`, linked in order.
void add_fibre(Particles& p, std::int32_t id, std::array<Real, 3> start, std::array<Real, 3> step,
               int n = 7) {
    ParticleIndex previous = 0;
    for (int k = 0; k < n; ++k) {
        std::array<Real, 3> x;
        for (int d = 0; d < 3; ++d) {
            x[d] = start[d] + k * step[d];
        }
        const ParticleIndex a =
            p.add(Kind::fibre, std::span<const Real>(x.data(), p.dimension()), 2065, 1e-4, id);
        if (k > 0) {
            p.links.add(previous, a, 0.002);
        }
        previous = a;
    }
}

analysis::SectionsReportInputs specimen(Real width) {
    analysis::SectionsReportInputs inputs;
    inputs.box.lo = {0, 0, 0};
    inputs.box.hi = {0.02, width, 0.01};
    return inputs;
}

TEST(SpecimenSections, OnlyFibresWhollyInsideAreAnalysed) {
    Particles p(3);
    add_fibre(p, 0, {0.002, 0.005, 0.005}, {0.002, 0, 0});     // along x, inside
    add_fibre(p, 1, {0.004, 0.002, 0.002}, {0.002, 0.001, 0}); // inclined, inside
    add_fibre(p, 2, {0.004, 0.005, 0.008}, {0, 0, 0.002});     // leaves through the top
    const auto inputs = specimen(0.01);
    ASSERT_EQ(specimen_fibres(p, inputs.box).size(), 2u);

    const fs::path out = fs::temp_directory_path() / ("ecc_specimen_" + std::to_string(::getpid()));
    fs::remove_all(out);
    RunSummary summary;
    analyse_specimen(p, inputs, out, summary);
    EXPECT_EQ(summary.indices.at("sections_fibres"), 2);
    EXPECT_TRUE(fs::exists(out / "sections.csv"));
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    // Fibre 0 crosses the sections at angle 0 (cos 1), fibre 1 at atan(1/2): every section
    // they cross has an orientation factor between cos(atan(1/2)) and 1.
    const Real theta = summary.indices.at("sections_orientation_factor_mean");
    EXPECT_GT(theta, std::cos(std::atan(0.5)) - 1e-12);
    EXPECT_LE(theta, 1.0);
    EXPECT_GT(summary.indices.at("sections_peak_stress_mean_Pa"), 0);
    fs::remove_all(out);
}

TEST(SpecimenSections, TwoDFibresLieInTheXZPlane) {
    Particles p(2);
    add_fibre(p, 0, {0.002, 0.004, 0}, {0.002, 0.0005, 0}); // (x, z)
    const auto chains = specimen_fibres(p, specimen(0.002).box);
    ASSERT_EQ(chains.size(), 1u);
    EXPECT_DOUBLE_EQ(chains[0].points[0].y(), 0.001); // the box's mid-y
    EXPECT_DOUBLE_EQ(chains[0].points[0].z(), 0.004);
    EXPECT_DOUBLE_EQ(chains[0].points[6].z(), 0.004 + 6 * 0.0005);
}

TEST(SpecimenSections, NoFibreInsideWritesNothing) {
    Particles p(3);
    add_fibre(p, 0, {0.002, 0.005, 0.05}, {0.002, 0, 0}); // above the specimen
    const fs::path out =
        fs::temp_directory_path() / ("ecc_specimen_none_" + std::to_string(::getpid()));
    RunSummary summary;
    analyse_specimen(p, specimen(0.01), out, summary);
    EXPECT_EQ(summary.indices.at("sections_fibres"), 0);
    EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace ecc
