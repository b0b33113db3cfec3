// The command line as a user meets it: each class of bad input gets one line on
// stderr naming the key (and file:line where there is one), exit status 2, and no
// output written; a good run writes its config, snapshot and summary.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Result {
    int status;
    std::string out;
    std::string err;
};

class CommandLineTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_cli_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path file(const std::string& name, const std::string& text) const {
        const fs::path path = dir_ / name;
        std::ofstream(path) << text;
        return path;
    }

    Result run(const std::string& arguments) const {
        const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
        const std::string command = std::string(ECC_ENGINE_EXE) + " " + arguments + " >" +
                                    out.string() + " 2>" + err.string();
        const int raw = std::system(command.c_str());
        auto slurp = [](const fs::path& p) {
            std::ifstream in(p);
            return std::string(std::istreambuf_iterator<char>(in), {});
        };
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
    }

    // Bad input: status 2, exactly one line on stderr containing every fragment, and the
    // run directory was not created.
    void expect_bad_input(const std::string& arguments,
                          const std::vector<std::string>& fragments) const {
        const fs::path out = dir_ / "run";
        const Result r = run(arguments + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        for (const auto& f : fragments) {
            EXPECT_NE(r.err.find(f), std::string::npos) << "'" << f << "' not in: " << r.err;
        }
        EXPECT_FALSE(fs::exists(out)) << "bad input must write nothing";
    }

    fs::path dir_;
};

TEST_F(CommandLineTest, UnknownCase) {
    expect_bad_input("--case no-such-case", {"no-such-case", "unknown case"});
}

TEST_F(CommandLineTest, UnknownKeyInFile) {
    const auto f = file("a.toml", "dx = 0.004\n\n[material]\nrho0 = 2000.0\n");
    expect_bad_input("--case kernel-check-3d --config " + f.string(),
                     {f.string() + ":3:", "'material'", "unknown key"});
}

TEST_F(CommandLineTest, UnknownKeyOnCommandLine) {
    expect_bad_input("--case kernel-check-3d --set no_such_key=1", {"no_such_key", "--set"});
}

TEST_F(CommandLineTest, WrongTypeInFile) {
    const auto f = file("b.toml", "# comment\njitter = 0.1\nlattice_count = \"many\"\n");
    expect_bad_input("--case kernel-check-3d --config " + f.string(),
                     {f.string() + ":3:", "'lattice_count'", "expected an integer"});
}

TEST_F(CommandLineTest, WrongTypeOnCommandLine) {
    expect_bad_input("--case kernel-check-3d --set dx=small", {"'dx'", "expected a number"});
}

TEST_F(CommandLineTest, ValueOutOfRange) {
    const auto f = file("c.toml", "h_over_dx = 9.0\n");
    expect_bad_input("--case kernel-check-3d --config " + f.string(),
                     {f.string() + ":1:", "'h_over_dx'", "out of range"});
    expect_bad_input("--case kernel-check-3d --set jitter=-0.1", {"'jitter'", "out of range"});
}

TEST_F(CommandLineTest, ChoiceNotAllowed) {
    expect_bad_input("--case kernel-check-2d --set kernel=gaussian",
                     {"'kernel'", "cubic_spline", "wendland_c2"});
}

TEST_F(CommandLineTest, MalformedFile) {
    const auto f = file("d.toml", "dx = 0.004\njitter = = 0.1\n");
    expect_bad_input("--case kernel-check-3d --config " + f.string(),
                     {f.string() + ":2:", "malformed TOML"});
}

TEST_F(CommandLineTest, GarbageBytesFile) {
    const auto f = file("e.toml", std::string("\x01\xff\xfe garbage \x80\n", 14));
    expect_bad_input("--case kernel-check-3d --config " + f.string(), {f.string() + ":1:"});
}

TEST_F(CommandLineTest, UnreadableFile) {
    expect_bad_input("--case kernel-check-3d --config " + (dir_ / "missing.toml").string(),
                     {"--config", "missing.toml"});
    // A directory where a file is expected (root can read any file, so use this).
    fs::create_directories(dir_ / "folder.toml");
    expect_bad_input("--case kernel-check-3d --config " + (dir_ / "folder.toml").string(),
                     {"--config", "folder.toml"});
}

TEST_F(CommandLineTest, FileForAnotherCase) {
    const auto f = file("f.toml", "case = \"kernel-check-2d\"\n");
    expect_bad_input("--case kernel-check-3d --config " + f.string(),
                     {f.string() + ":1:", "'case'", "kernel-check-2d"});
}

TEST_F(CommandLineTest, BadOptionValue) {
    expect_bad_input("--case kernel-check-3d --threads 0", {"--threads"});
    expect_bad_input("--case kernel-check-3d --seed x", {"--seed"});
    expect_bad_input("--case kernel-check-3d --no-such-option", {"--no-such-option"});
}

TEST_F(CommandLineTest, HelpVersionAndCaseList) {
    const Result help = run("--help");
    EXPECT_EQ(help.status, 0);
    for (const char* option : {"--case", "--config", "--set", "--threads", "--out", "--seed",
                               "--list-cases", "--version"}) {
        EXPECT_NE(help.out.find(option), std::string::npos) << option;
    }
    const Result version = run("--version");
    EXPECT_EQ(version.status, 0);
    EXPECT_NE(version.out.find(ECC_VERSION), std::string::npos);
    const Result list = run("--list-cases");
    EXPECT_EQ(list.status, 0);
    EXPECT_NE(list.out.find("kernel-check-3d"), std::string::npos);
    EXPECT_NE(list.out.find("ubox"), std::string::npos);
}

// Precedence: defaults < file < --set < --seed; the resolved config reruns as it is.
TEST_F(CommandLineTest, OverridesAndResolvedConfigRerun) {
    const auto f = file("g.toml", "case = \"kernel-check-2d\"\nlattice_count = 24\njitter = 0.2\n"
                                  "seed = 5\n");
    const fs::path out = dir_ / "first";
    const Result r = run("--config " + f.string() +
                         " --set jitter=0.1 --seed 9 --threads 2 "
                         "--out " +
                         out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name :
         {"config.toml", "summary.json", "snapshots.pvd", "snapshots/step_000000.vtu"}) {
        EXPECT_TRUE(fs::exists(out / name)) << name;
    }
    std::ifstream config(out / "config.toml");
    const std::string resolved(std::istreambuf_iterator<char>(config), {});
    EXPECT_NE(resolved.find("lattice_count = 24"), std::string::npos) << resolved;
    EXPECT_NE(resolved.find("jitter = 0.1"), std::string::npos) << resolved;
    EXPECT_NE(resolved.find("seed = 9"), std::string::npos) << resolved;

    const fs::path again = dir_ / "again";
    const Result rerun =
        run("--config " + (out / "config.toml").string() + " --threads 1 --out " + again.string());
    ASSERT_EQ(rerun.status, 0) << rerun.err;
    auto summary = [](const fs::path& p) {
        std::ifstream in(p / "summary.json");
        return nlohmann::json::parse(in);
    };
    const auto a = summary(out), b = summary(again);
    EXPECT_EQ(a["particles"]["mortar"], 24 * 24);
    EXPECT_EQ(a["indices"], b["indices"]) << "same config and seed, other thread count";
}

// The run log (README: "the run log on stderr", issue 6: the progress line on stderr)
// leaves stdout to what a command prints, so that --print-config can be redirected into a
// case file.
TEST_F(CommandLineTest, TheRunLogGoesToStderrAndStdoutCarriesTheCommandsOutput) {
    const fs::path out = dir_ / "run";
    const Result r = run("--case hydrostatic-2d --set dx=0.02 --set t_end=0.05 --threads 1 --out " +
                         out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("case hydrostatic-2d: running into " + out.string()), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("summary " + (out / "summary.json").string()), std::string::npos) << r.err;

    const Result printed = run("--case hydrostatic-2d --print-config");
    ASSERT_EQ(printed.status, 0) << printed.err;
    EXPECT_EQ(printed.err, "");
    EXPECT_NE(printed.out.find("case = 'hydrostatic-2d'"), std::string::npos) << printed.out;
}

TEST_F(CommandLineTest, BridgingSubcommand) {
    const fs::path out = dir_ / "law";
    const Result r = run("bridging --vf 0.02 --angles 0:90 --dist uniform --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(out / "summary.json");
    const auto summary = nlohmann::json::parse(in);
    // The 2 % random law peaks at a few MPa within a fraction of a millimetre (bridging.md;
    // the source study: 5.3 MPa at about 0.15 mm).
    EXPECT_GT(summary["peak_stress_Pa"].get<double>(), 1e6);
    EXPECT_LT(summary["peak_stress_Pa"].get<double>(), 1e7);
    EXPECT_GT(summary["delta_at_peak_m"].get<double>(), 0.0);
    EXPECT_LT(summary["delta_at_peak_m"].get<double>(), 1e-3);
    EXPECT_TRUE(fs::exists(out / "bridging_curve.csv"));

    expect_bad_input("bridging --angles 10:5", {"--angles"});
    expect_bad_input("bridging --dist cosine", {"--dist", "cosine"});
    expect_bad_input("bridging --vf 0.03", {"--vf"});
}

} // namespace
