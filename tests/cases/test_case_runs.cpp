// Every workability test and casting runs end to end, briefly: a coarse resolution (2D dx
// doubled or tripled, 3D tripled; the U-box 10 mm, where its 13 mm bars still get four
// particles a ring: at 12 mm, three, and the run goes unstable in its first steps),
// 0.01 s simulated, the implicit viscosity. Each must finish with status "ok" (no particle
// through a wall or out of the domain, no instability), write its monitors with the
// case's columns, and report its indices. The 3D runs leave the fibres out
// (fibre_count = 0): at such coarse spacings a fibre's particles (2 mm apart, each with a
// 12 mm cell's mass) make a transient of tens of m/s and a time step a tenth of the
// acoustic one. The flow itself is checked over 0.3 s in
// tests/validation/test_case_flow.cpp.
#include <cmath>

#include <gtest/gtest.h>

#include "cases/case_run_support.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

struct BriefRun {
    std::string name;
    std::string settings;
    std::vector<std::string> columns; // the case's monitor columns
    std::vector<std::string> indices; // indices every run reports
};

void PrintTo(const BriefRun& run, std::ostream* os) {
    *os << run.name;
}

class CaseRunTest : public ::testing::TestWithParam<BriefRun> {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_case_run_" + std::to_string(::getpid()) + "_" + GetParam().name);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_P(CaseRunTest, RunsEndToEnd) {
    const BriefRun& run = GetParam();
    const fs::path out = dir_ / "run";
    const test::EngineResult r =
        test::run_engine("--case " + run.name + " " + run.settings +
                             " --set t_end=0.01 --set output_interval=0.005"
                             " --set viscosity_solver=implicit --set viscous_form=pair --out " +
                             out.string(),
                         dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json summary = test::read_json(out / "summary.json");
    EXPECT_EQ(summary["status"], "ok");
    EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 0.01, 1e-15); // lands on t_end
    const auto monitors = test::read_monitors(out / "monitors.csv");
    for (const std::string& column : run.columns) {
        ASSERT_TRUE(monitors.count(column)) << column;
        EXPECT_GE(monitors.at(column).size(), 3u) << column;
        for (const double v : monitors.at(column)) {
            EXPECT_TRUE(std::isfinite(v)) << column;
        }
    }
    for (const std::string& index : run.indices) {
        EXPECT_TRUE(summary["indices"].contains(index)) << index;
    }
    EXPECT_EQ(summary["indices"]["flow_stopped"], 0); // 0.01 s is too short to stop
}

// The run ends once the flow has stopped: with a threshold no particle reaches (10 m/s)
// the quiet spell starts when the last moving part is done, the cone removed after a
// 1 mm lift (t = 0.01 s), and lasts flow_stop_duration.
TEST(CaseRunStop, TheRunEndsWhenTheFlowHasStopped) {
    const fs::path dir =
        fs::temp_directory_path() / ("ecc_case_stop_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const test::EngineResult r = test::run_engine(
        "--case slump-mini-2d --set dx=0.004 --set t_end=1 --set cone_lift_clearance=0.001"
        " --set flow_stop_speed=10 --set flow_stop_duration=0.005"
        " --set viscosity_solver=implicit --set viscous_form=pair --out " +
            (dir / "run").string(),
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json summary = test::read_json(dir / "run" / "summary.json");
    EXPECT_EQ(summary["status"], "ok");
    EXPECT_EQ(summary["indices"]["flow_stopped"], 1);
    const double stop = summary["indices"]["flow_stop_s"].get<double>();
    EXPECT_GE(stop, 0.01);
    EXPECT_LT(stop, 0.011); // the first step at or after the removal (dt < 1 ms)
    const double end = summary["simulated_time_s"].get<double>();
    EXPECT_GE(end, stop + 0.005);
    EXPECT_LT(end, stop + 0.006);
    fs::remove_all(dir);
}

const std::string coarse_2d = "--set dx=0.004";
const std::string coarse_3d = "--set dx=0.012 --set fibre_count=0";
const std::vector<std::string> slump_columns = {"spread_m", "Gamma"};
const std::vector<std::string> slump_indices = {"spread_m", "Gamma", "flow_stopped"};
const std::vector<std::string> funnel_columns = {"discharged_fraction", "outlet_speed_m_s"};
const std::vector<std::string> funnel_indices = {"discharged_fraction", "max_outlet_speed_m_s",
                                                 "flow_stopped"};
const std::vector<std::string> ubox_columns = {"H_m", "H1_m", "fibres_passed"};
const std::vector<std::string> ubox_indices = {"H_m", "H1_m", "H0_m", "L", "fibres_passed"};
const std::vector<std::string> casting_columns = {"mould_fraction"};
const std::vector<std::string> casting_indices = {"mould_fraction", "sections_fibres",
                                                  "flow_stopped"};

INSTANTIATE_TEST_SUITE_P(
    WorkabilityCases, CaseRunTest,
    ::testing::Values(
        BriefRun{"slump-mini-2d", coarse_2d, slump_columns, slump_indices},
        BriefRun{"slump-2d", coarse_2d, slump_columns, slump_indices},
        BriefRun{"slump-mini", "--set dx=0.006 --set fibre_count=0", slump_columns, slump_indices},
        BriefRun{"slump", coarse_3d, slump_columns, slump_indices},
        BriefRun{"vfunnel", coarse_3d, funnel_columns, funnel_indices},
        BriefRun{"ubox", "--set dx=0.01 --set fibre_count=0", ubox_columns, ubox_indices},
        BriefRun{"ubox-nobars", coarse_3d, ubox_columns, ubox_indices},
        BriefRun{"beam", coarse_3d, casting_columns, casting_indices},
        BriefRun{"beam-t30", coarse_3d, casting_columns, casting_indices},
        BriefRun{"beam-t50", coarse_3d, casting_columns, casting_indices},
        BriefRun{"beam-t100", coarse_3d, casting_columns, casting_indices},
        BriefRun{"slab-2d", "--set dx=0.006", casting_columns, casting_indices}),
    [](const ::testing::TestParamInfo<BriefRun>& info) {
        std::string name = info.param.name;
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

} // namespace
} // namespace ecc
