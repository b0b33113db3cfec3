// Every workability test and casting run at a coarse resolution (dx doubled) for 0.3 s,
// with the implicit viscosity (the explicit viscous limit of the Cross model,
// mu_0 = 1000 mu_B, would need ~1e6 steps). Each must finish with status "ok" (no particle
// through a wall or out of the domain, no instability) and its monitors must show the
// flow under way: the spread grows after the lift, the discharged fraction rises, material
// appears in chamber 2 and in the mould. Minutes per case (label validation); the default
// suite's tests/cases/test_case_runs.cpp runs every case for a few steps.
#include <gtest/gtest.h>

#include "cases/case_run_support.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

struct FlowRun {
    std::string name;
    std::string settings; // the coarse resolution and short time
    std::string column;   // the monitor that must grow from its first to its last row
    double least_growth;  // by more than this
};

void PrintTo(const FlowRun& run, std::ostream* os) {
    *os << run.name;
}

class CaseFlowTest : public ::testing::TestWithParam<FlowRun> {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_case_flow_" + std::to_string(::getpid()) + "_" + GetParam().name);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

const std::string implicit = " --set viscosity_solver=implicit --set viscous_form=pair";

TEST_P(CaseFlowTest, RunsAndItsMonitorsShowTheFlow) {
    const FlowRun& run = GetParam();
    const fs::path out = dir_ / "run";
    const test::EngineResult r = test::run_engine(
        "--case " + run.name + " " + run.settings + implicit + " --out " + out.string(), dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json summary = test::read_json(out / "summary.json");
    EXPECT_EQ(summary["status"], "ok"); // no particle crossed a wall or left the domain
    const auto monitors = test::read_monitors(out / "monitors.csv");
    ASSERT_TRUE(monitors.count(run.column)) << run.column;
    const std::vector<double>& values = monitors.at(run.column);
    ASSERT_GE(values.size(), 2u);
    EXPECT_GT(values.back() - values.front(), run.least_growth)
        << run.column << " from " << values.front() << " to " << values.back();
    if (run.name == "beam") { // the fill reached the mould: the sections analysis ran
        EXPECT_GT(summary["indices"]["sections_fibres"].get<double>(), 0);
        EXPECT_TRUE(fs::exists(out / "analysis" / "sections.csv"));
        EXPECT_TRUE(summary["indices"].contains("sections_orientation_factor_mean"));
    }
}

const std::string short_2d = "--set dx=0.004 --set t_end=0.3 --set output_interval=0.1";
const std::string short_3d = "--set dx=0.008 --set t_end=0.3 --set output_interval=0.1";

INSTANTIATE_TEST_SUITE_P(
    WorkabilityCases, CaseFlowTest,
    ::testing::Values(
        // The spread grows by more than 1 mm once the cone has lifted. The mini cones first
        // settle by about a spacing (the t = 0 spread is the lattice's extent), so they run
        // 0.5 s (lifted 50 mm of their 60): at 0.3 s the mini cones' spread was still 1.4 mm
        // (2D) and 0.5 mm (3D) below its t = 0 value.
        FlowRun{"slump-mini-2d", "--set dx=0.004 --set t_end=0.5 --set output_interval=0.1",
                "spread_m", 0.001},
        FlowRun{"slump-2d", short_2d, "spread_m", 0.001},
        FlowRun{"slump-mini", "--set dx=0.004 --set t_end=0.5 --set output_interval=0.1",
                "spread_m", 0.001},
        FlowRun{"slump", short_3d, "spread_m", 0.001},
        // The rest only has to start: some material past the outlet, in chamber 2, in the
        // mould.
        FlowRun{"vfunnel", short_3d, "discharged_fraction", 0}, FlowRun{"ubox", short_3d, "H_m", 0},
        FlowRun{"ubox-nobars", short_3d, "H_m", 0},
        // The lid 60 mm above the floor (10 mm above the specimen) so that fibres reach it.
        FlowRun{"beam", short_3d + " --set lid_height=0.06", "mould_fraction", 0},
        FlowRun{"beam-t30", short_3d, "mould_fraction", 0},
        FlowRun{"beam-t50", short_3d, "mould_fraction", 0},
        FlowRun{"beam-t100", short_3d, "mould_fraction", 0},
        FlowRun{"slab-2d", short_2d, "mould_fraction", 0}),
    [](const ::testing::TestParamInfo<FlowRun>& info) {
        std::string name = info.param.name;
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

} // namespace
} // namespace ecc
