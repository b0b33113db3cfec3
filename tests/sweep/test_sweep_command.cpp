// `ecc_engine sweep` as a user meets it (calibration.md): a table with every index, the
// same whatever the jobs, threads or ranks; a sweep interrupted halfway resumes to that same
// table; bad input refused in one line before anything is written.
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_process_support.hpp"
#include "engine_run_support.hpp"

namespace ecc::test {
namespace {

namespace fs = std::filesystem;

// Three coarse, short mini-cone runs (about a second each in Release).
const std::vector<std::string> sweep_arguments = {
    "sweep",    "--case", "slump-mini-2d", "--vary", "tau_B=60,120,180", "--set",
    "dx=0.006", "--set",  "t_end=1.5",     "--set",  "fibre_count=0"};

std::vector<std::string> with(std::vector<std::string> arguments,
                              const std::vector<std::string>& more) {
    arguments.insert(arguments.end(), more.begin(), more.end());
    return arguments;
}

// sweep.csv without its last column (the wall time, the one figure that may differ).
std::string table_without_wall_time(const fs::path& sweep_dir) {
    const std::string text = slurp(sweep_dir / "sweep.csv");
    std::string out;
    std::size_t begin = 0;
    while (begin < text.size()) {
        const std::size_t end = text.find('\n', begin);
        const std::string line = text.substr(begin, end - begin);
        out += line.substr(0, line.rfind(',')) + "\n";
        begin = end + 1;
    }
    return out;
}

class SweepCommandTest : public ::testing::Test {
protected:
    // The reference: two runs at once, one thread each.
    static void SetUpTestSuite() {
        scratch_ = new TempDir;
        const int status = run(with(sweep_arguments, {"--jobs", "2", "--threads", "1", "--out",
                                                      (scratch_->path() / "reference").string()}),
                               scratch_->path() / "reference.err");
        ASSERT_EQ(status, 0) << slurp(scratch_->path() / "reference.err");
    }
    static void TearDownTestSuite() {
        delete scratch_;
        scratch_ = nullptr;
    }
    static fs::path reference() { return scratch_->path() / "reference"; }
    static fs::path path(const std::string& name) { return scratch_->path() / name; }

    static TempDir* scratch_;
};

TempDir* SweepCommandTest::scratch_ = nullptr;

TEST_F(SweepCommandTest, TableHasEveryRunAndIndex) {
    const std::string table = slurp(reference() / "sweep.csv");
    EXPECT_EQ(line_count(table), 4u) << table;
    EXPECT_TRUE(table.starts_with("run,tau_B,status,Gamma,")) << table;
    EXPECT_NE(table.find(",spread_m,"), std::string::npos) << table;
    EXPECT_NE(table.find("\n002-tau_B=180,180,ok,"), std::string::npos) << table;
    EXPECT_TRUE(fs::is_regular_file(reference() / "sweep.png"));
    // Each point is an ordinary run directory with its own config.
    EXPECT_NE(slurp(reference() / "001-tau_B=120" / "config.toml").find("tau_B = 120"),
              std::string::npos);
    // A stiffer mortar spreads less: the runs really took their points' values.
    const auto spread = [&](const std::string& run) {
        return summary_of(reference() / run)["indices"]["spread_m"].get<double>();
    };
    EXPECT_GT(spread("000-tau_B=60"), spread("001-tau_B=120"));
    EXPECT_GT(spread("001-tau_B=120"), spread("002-tau_B=180"));
}

TEST_F(SweepCommandTest, InterruptedHalfwayResumesToTheSameTable) {
    const fs::path dir = path("interrupted");
    const Process sweep =
        start(with(sweep_arguments, {"--jobs", "1", "--threads", "2", "--out", dir.string()}),
              path("interrupted.err"));
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!(fs::exists(dir / "000-tau_B=60" / "summary.json") &&
             lines_in(dir / "001-tau_B=120" / "monitors.csv") >= 3) &&
           std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(sweep.pid, SIGINT);
    ASSERT_EQ(wait_for(sweep), 130) << slurp(path("interrupted.err"));
    const std::string halfway = slurp(dir / "sweep.csv");
    EXPECT_NE(halfway.find("\n000-tau_B=60,60,ok,"), std::string::npos) << halfway;
    EXPECT_NE(halfway.find("\n001-tau_B=120,120,interrupted,"), std::string::npos) << halfway;
    EXPECT_NE(halfway.find("\n002-tau_B=180,180,not run,"), std::string::npos) << halfway;

    ASSERT_EQ(run(with(sweep_arguments, {"--out", dir.string()}), path("resumed.err")), 0)
        << slurp(path("resumed.err"));
    EXPECT_EQ(table_without_wall_time(dir), table_without_wall_time(reference()));
    EXPECT_NE(slurp(dir / "001-tau_B=120" / "run.log").find("restarted from checkpoint.bin"),
              std::string::npos);
    const std::string first_log = slurp(dir / "000-tau_B=60" / "run.log");
    EXPECT_EQ(first_log.find("running into"), first_log.rfind("running into"))
        << "the finished run was run again";
}

TEST_F(SweepCommandTest, MpiRanksGiveTheSameTable) {
#ifndef ECC_MPIEXEC
    GTEST_SKIP() << "built without MPI (scripts/setup.sh installs libopenmpi-dev)";
#else
    const fs::path dir = path("mpi");
    std::string command = fmt::format("'{}' -n 2 --allow-run-as-root --oversubscribe '{}'",
                                      ECC_MPIEXEC, ECC_ENGINE_EXE);
    for (const std::string& a : with(sweep_arguments, {"--out", dir.string()})) {
        command += " '" + a + "'";
    }
    command += " >'" + path("mpi.err").string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << slurp(path("mpi.err"));
    EXPECT_NE(slurp(path("mpi.err")).find("on rank 1 of 2"), std::string::npos)
        << slurp(path("mpi.err"));
    EXPECT_EQ(table_without_wall_time(dir), table_without_wall_time(reference()));
#endif
}

// Bad input: status 2, one line naming the key or point, and no sweep directory.
TEST_F(SweepCommandTest, BadInputIsRefusedBeforeAnythingIsWritten) {
    const auto expect_refused = [&](const std::vector<std::string>& arguments,
                                    const std::vector<std::string>& fragments) {
        const fs::path dir = path("refused");
        const int status = run(with(arguments, {"--out", dir.string()}), path("refused.err"));
        const std::string err = slurp(path("refused.err"));
        EXPECT_EQ(status, 2) << err;
        EXPECT_EQ(line_count(err), 1u) << err;
        for (const std::string& fragment : fragments) {
            EXPECT_NE(err.find(fragment), std::string::npos) << err;
        }
        EXPECT_FALSE(fs::exists(dir)) << err;
    };
    expect_refused({"sweep", "--case", "slump-mini-2d", "--vary", "no_such_key=1,2"},
                   {"no_such_key"});
    expect_refused({"sweep", "--case", "slump-mini-2d", "--vary", "tau_B=60,abc"},
                   {"001-tau_B=abc", "tau_B"});
    expect_refused({"sweep", "--case", "slump-mini-2d", "--vary", "cone_height=0.05,0"},
                   {"001-cone_height=0", "cone_height"});
    expect_refused(
        {"sweep", "--case", "slump-mini-2d", "--zip", "--vary", "tau_B=60,120", "--vary", "mu_B=5"},
        {"--zip", "mu_B"});
    expect_refused(
        {"sweep", "--case", "slump-mini-2d", "--vary", "tau_B=60,120", "--set", "tau_B=100"},
        {"tau_B", "--set"});
    expect_refused({"sweep", "--case", "no-such-case", "--vary", "tau_B=60"}, {"no-such-case"});
}

} // namespace
} // namespace ecc::test
