// Restart of the cases that keep per-step measurement state (issue 7): a run interrupted
// by SIGINT and continued with `--restart` ends with the uninterrupted run's snapshots,
// index, monitors and indices, byte for byte, at 1 and 2 threads. The interruption falls
// where the lost state would change the result: in the slump test's quiet spell (the
// flow-stop watch has its start and must end the run at the same step), and in the dam
// break after the first experimental points (the front history behind its error indices);
// and a column on the implicit pressure (its state: the pressure, the warm start).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_process_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ecc::test;

// The mini slump test, 2D, at twice its dx with the implicit viscosity (as
// tests/cases/test_case_runs.cpp): the cone is removed after a 1 mm lift (t = 0.01 s) and
// no particle reaches the 10 m/s threshold, so the quiet spell starts then and the run
// ends 0.06 s later, having stopped; a monitor row every 0.01 s. About 1.5 s of wall time.
std::vector<std::string> slump_run(const fs::path& out, int threads) {
    return {"--case",    "slump-mini-2d",
            "--set",     "dx=0.004",
            "--set",     "t_end=1",
            "--set",     "output_interval=0.01",
            "--set",     "cone_lift_clearance=0.001",
            "--set",     "flow_stop_speed=10",
            "--set",     "flow_stop_duration=0.06",
            "--set",     "viscosity_solver=implicit",
            "--set",     "viscous_form=pair",
            "--out",     out.string(),
            "--threads", std::to_string(threads)};
}

// The dam break at 10 particles across the column (dx = a/10), to T = 3.5 (t = 0.3 s), a
// monitor row every 0.02 s (T = 0.23). About 1.7 s of wall time.
std::vector<std::string> dambreak_run(const fs::path& out, int threads) {
    return {"--case",    "dambreak-2d",          "--set", "dx=0.0146",
            "--set",     "output_interval=0.02", "--out", out.string(),
            "--threads", std::to_string(threads)};
}

// The settled column with the implicit pressure (its warm start is the pressure field the
// checkpoint keeps), to t = 0.5 s, a row every 0.02 s. About 1.5 s of wall time.
std::vector<std::string> implicit_column_run(const fs::path& out, int threads) {
    return {"--case", "hydrostatic-2d", "--set",     "pressure_solver=implicit",
            "--set",  "t_end=0.5",      "--set",     "output_interval=0.02",
            "--out",  out.string(),     "--threads", std::to_string(threads)};
}

using CaseRun = std::vector<std::string> (*)(const fs::path&, int);

class RestartCaseTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_restart_case_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Runs `case_run` uninterrupted into a/, and into b/ interrupted once it has written
    // `rows` monitor rows; returns the summaries of a and of the interrupted b.
    std::pair<nlohmann::json, nlohmann::json> run_both(CaseRun case_run, int threads,
                                                       std::size_t rows) {
        const fs::path a = dir_ / "a", b = dir_ / "b";
        EXPECT_EQ(run(case_run(a, threads), dir_ / "a.err"), 0) << slurp(dir_ / "a.err");
        EXPECT_EQ(run_interrupted(case_run(b, threads), b, dir_ / "b.err", rows), 130)
            << slurp(dir_ / "b.err");
        return {summary_of(a), summary_of(b)};
    }

    // Restarts b/ and compares it with a/.
    void restart_and_compare(int threads, int interrupted_step, std::size_t min_snapshots) {
        const fs::path a = dir_ / "a", b = dir_ / "b";
        ASSERT_EQ(run({"--restart", b.string(), "--threads", std::to_string(threads)},
                      dir_ / "restart.err"),
                  0)
            << slurp(dir_ / "restart.err");
        fs::remove(b / "snapshots" / step_file("interrupted_step_", interrupted_step));
        expect_same_result(a, b, min_snapshots);
    }

    void slump_restarts(int threads) {
        const auto [a, b] = run_both(slump_run, threads, 4);
        ASSERT_EQ(a["indices"]["flow_stopped"], 1) << a.dump();
        ASSERT_EQ(b["status"], "interrupted");
        // Interrupted inside the quiet spell: after its start, before the run's end.
        const double quiet_since = a["indices"]["flow_stop_s"].get<double>();
        const double at = b["simulated_time_s"].get<double>();
        ASSERT_GT(at, quiet_since) << "interrupted before the quiet spell";
        ASSERT_LT(at, a["simulated_time_s"].get<double>()) << "the run ended before the signal";
        restart_and_compare(threads, b["steps"].get<int>(), 7);
    }

    void dambreak_restarts(int threads) {
        const auto [a, b] = run_both(dambreak_run, threads, 5);
        ASSERT_EQ(b["status"], "interrupted");
        // Past T = 0.832, the first points of both experiments (t = T / sqrt(2 g / a)).
        const double at = b["simulated_time_s"].get<double>();
        ASSERT_GT(at, 0.832 / std::sqrt(2 * 9.81 / 0.146));
        ASSERT_LT(at, a["simulated_time_s"].get<double>()) << "the run ended before the signal";
        restart_and_compare(threads, b["steps"].get<int>(), 16);
    }

    void implicit_column_restarts(int threads) {
        const auto [a, b] = run_both(implicit_column_run, threads, 8);
        ASSERT_EQ(b["status"], "interrupted");
        ASSERT_LT(b["simulated_time_s"].get<double>(), a["simulated_time_s"].get<double>())
            << "the run ended before the signal";
        restart_and_compare(threads, b["steps"].get<int>(), 20);
    }

    fs::path dir_;
};

TEST_F(RestartCaseTest, SlumpInItsQuietSpellRestartsBitForBitOneThread) {
    slump_restarts(1);
}

TEST_F(RestartCaseTest, SlumpInItsQuietSpellRestartsBitForBitTwoThreads) {
    slump_restarts(2);
}

TEST_F(RestartCaseTest, DamBreakWithItsFrontHistoryRestartsBitForBitOneThread) {
    dambreak_restarts(1);
}

TEST_F(RestartCaseTest, DamBreakWithItsFrontHistoryRestartsBitForBitTwoThreads) {
    dambreak_restarts(2);
}

TEST_F(RestartCaseTest, ImplicitPressureColumnRestartsBitForBitTwoThreads) {
    implicit_column_restarts(2);
}

} // namespace
