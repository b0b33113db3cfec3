// The full-length validation runs of cases.md at default resolution (issue: the workability
// tests and castings): the 2D slump cones, the V-funnel, the U-box and the beam casting,
// with the implicit viscous step (viscosity_solver = implicit, viscous_form = pair: the
// explicit viscous limit of mu_0 = 1000 mu_B would need ~1e8 steps). Each writes its
// summary to perf/validation/<case>.json; docs/validation.md's table sets those figures
// beside the source study's and the experiments'. As with the material law
// (test_bridging_validation.cpp), the comparison is reported, not enforced: the tests assert
// the physical facts every correct run has. Hours each on 2 cores (label validation).
// A run longer than a working session is carried across sessions by
// scripts/validation-relay.sh, which writes the same record; RecordedRun applies the same
// checks to the records under perf/validation/ as they are.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "engine_run_support.hpp"
#include "io/atomic_file.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

double index(const nlohmann::json& summary, const std::string& name) {
    EXPECT_TRUE(summary["indices"].contains(name)) << name;
    return summary["indices"].value(name, -1.0);
}

fs::path record_of(const std::string& name) {
    return fs::path(ECC_TESTS_DIR).parent_path() / "perf" / "validation" / (name + ".json");
}

// What every correct full-length run of the case has.
void expect_physical(const std::string& name, const nlohmann::json& summary) {
    EXPECT_EQ(summary["case"], name);
    EXPECT_EQ(summary["status"], "ok"); // no particle through a wall or out of the domain

    if (name == "slump-mini-2d" || name == "slump-2d") {
        // The cone slumped: the spread beyond its base d0 (0.1 / 0.2 m), Gamma > 0.
        const double d0 = name == "slump-2d" ? 0.2 : 0.1;
        EXPECT_GT(index(summary, "spread_m"), d0);
        EXPECT_GT(index(summary, "Gamma"), 0);
    } else if (name == "vfunnel") {
        // The funnel emptied (less than 0.5 % left above the outlet) within the 12.5 s.
        EXPECT_GT(index(summary, "discharged_fraction"), 0.995);
        EXPECT_GT(index(summary, "R"), 0);
    } else if (name == "ubox") {
        // Chamber 2 fills no higher than chamber 1 (at most level), and the volume is kept:
        // 100 H0 = 100 (H + H1) + 10 (H + H1)/2, the 10 mm gate between the 100 mm chambers
        // filled to about the mean of the two levels, so H + H1 = H0 / 1.05; to 5 % of H0
        // (the heights are mean free surfaces of a particle layer; H0 is measured alike).
        const double h = index(summary, "H_m"), h1 = index(summary, "H1_m");
        const double h0 = index(summary, "H0_m");
        EXPECT_GT(h, 0);
        EXPECT_LE(h, h1 + 0.01 * h0);
        EXPECT_NEAR(h + h1, h0 / 1.05, 0.05 * h0);
    } else if (name == "beam") {
        // The feed emptied into the mould and the sections analysis ran on its fibres.
        EXPECT_GT(index(summary, "mould_fraction"), 0.95);
        EXPECT_GT(index(summary, "sections_fibres"), 0);
    }
}

class FullLengthRun : public ::testing::TestWithParam<std::string> {};

TEST_P(FullLengthRun, ReachesTheEndAndItsIndicesArePhysical) {
    const std::string name = GetParam();
    const test::TempDir dir;
    const fs::path out = dir / "run";
    const test::Command c = test::run_engine(
        dir, "--case " + name + " --set viscosity_solver=implicit --set viscous_form=pair --out '" +
                 out.string() + "'");
    ASSERT_EQ(c.exit_status, 0) << c.err;
    const nlohmann::json summary = test::read_summary(out);
    create_output_directory(record_of(name).parent_path());
    write_file_atomically(record_of(name), summary.dump(2) + "\n");
    expect_physical(name, summary);
}

// The record kept under perf/validation/ (by the run above, or by a relayed run).
class RecordedRun : public ::testing::TestWithParam<std::string> {};

TEST_P(RecordedRun, IsThatOfAPhysicalRun) {
    const std::string name = GetParam();
    if (!fs::exists(record_of(name))) {
        GTEST_SKIP() << "no record " << record_of(name);
    }
    std::ifstream in(record_of(name));
    expect_physical(name, nlohmann::json::parse(in));
}

const auto full_length_cases =
    ::testing::Values("slump-mini-2d", "slump-2d", "vfunnel", "ubox", "beam");
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}
INSTANTIATE_TEST_SUITE_P(Validation, FullLengthRun, full_length_cases, test_name);
INSTANTIATE_TEST_SUITE_P(Validation, RecordedRun, full_length_cases, test_name);

} // namespace
} // namespace ecc
