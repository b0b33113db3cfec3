// Issue 35 through the real executable: scenes that in-range values make impossible are
// refused by the validation stage in one line naming the key, with nothing written; an
// --out directory holding a run is refused unless --overwrite; unmeasured indices are null
// with a note; the messages name the option the user gave.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "app/case_registry.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Result {
    int status;
    std::string out;
    std::string err;
};

class SceneValidationTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_validation_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    Result run(const std::string& arguments) const {
        const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
        const int raw = std::system((std::string(ECC_ENGINE_EXE) + " " + arguments + " >" +
                                     out.string() + " 2>" + err.string())
                                        .c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
    }

    // Status 2, one line holding every fragment, and `out` (the --out given) not created.
    void expect_refused(const std::string& arguments, const std::vector<std::string>& fragments,
                        const fs::path& out) const {
        const Result r = run(arguments);
        EXPECT_EQ(r.status, 2) << arguments << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        for (const auto& f : fragments) {
            EXPECT_NE(r.err.find(f), std::string::npos) << "'" << f << "' not in: " << r.err;
        }
        EXPECT_FALSE(fs::exists(out)) << arguments;
    }

    void expect_refused_scene(const std::string& arguments,
                              const std::vector<std::string>& fragments) const {
        const fs::path out = dir_ / "run";
        expect_refused(arguments + " --out " + out.string(), fragments, out);
    }

    fs::path dir_;
};

TEST_F(SceneValidationTest, ImpossibleScenesAreRefusedNamingTheKey) {
    // An empty fluid set (was a segfault), two fluid particles (was a run "ok").
    expect_refused_scene("--case dambreak-2d --set dx=0.15 --set t_end=0.01", {"dx = 0.15"});
    expect_refused_scene("--case dambreak-2d --set dx=0.146", {"dx = 0.146", "2 mortar"});
    // A periodic axis under three cell edges (was terminate in CellGrid).
    expect_refused_scene("--case poiseuille-2d --set dx=0.002 --set h_over_dx=3",
                         {"h_over_dx = 3", "periodic axis"});
    // An empty fill region (was terminate in add_fibres).
    expect_refused_scene("--case vfunnel --set dx=0.04", {"dx = 0.04", "fill region"});
    // Far too many particles for the machine: refused with the figures, before allocating.
    expect_refused_scene("--case dambreak-2d --set dx=1e-5", {"dx = 1e-05", "GiB", "raise dx"});
    expect_refused_scene("--case ubox --set dx=1e-5", {"dx = 1e-05", "GiB"});
    // A part lifted 100 m: a domain of 6e7 cells.
    expect_refused_scene("--case slump --set cone_lift_clearance=100", {"grid cells", "GiB"});
    // No sound speed, so no time-step limit (was non-finite at step 1).
    expect_refused_scene("--case dambreak-2d --set gravity=0", {"gravity = 0", "sound speed"});
    expect_refused_scene("--case slump-mini-2d --set gravity=0", {"gravity = 0"});
    // The interface law (walls.md section 2) needs dummy walls, and its parameters >= 0.
    expect_refused_scene(
        "--case slump-mini-2d --set wall_model=repulsive --set wall_slip=interface",
        {"wall_slip = interface", "wall_model = dummy"});
    expect_refused_scene(
        "--case slump-mini-2d --set wall_slip=interface --set wall_yield_stress=-1",
        {"wall_yield_stress"});
    // The implicit pressure's boundary is the dummy wall (incompressible.md).
    expect_refused_scene(
        "--case slump-mini-2d --set wall_model=repulsive --set pressure_solver=implicit",
        {"pressure_solver = implicit", "wall_model = dummy"});
    // Free slip under a wall stress above tau_0i: no steady channel flow.
    expect_refused_scene("--case poiseuille-2d --set wall_slip=interface --set wall_yield_stress=0 "
                         "--set wall_slip_coefficient=0",
                         {"wall_slip_coefficient = 0", "no steady state"});
}

TEST_F(SceneValidationTest, CheckBuildsTheSceneAndWritesNothing) {
    const fs::path out = dir_ / "run";
    const Result r = run("--case slump-mini-2d --check --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("inputs and scene checked"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    expect_refused("--case slump-mini-2d --set dx=0.5 --check --out " + out.string(), {"dx"}, out);
}

TEST_F(SceneValidationTest, AnExistingRunIsRefusedUnlessOverwrite) {
    const fs::path out = dir_ / "run";
    const std::string quick =
        "--case hydrostatic-2d --set dx=0.02 --set t_end=0.01 --out " + out.string();
    ASSERT_EQ(run(quick).status, 0);
    const std::string config = slurp(out / "config.toml");
    std::ofstream(out / "snapshots" / "old_step.vtu") << "from the old run";
    std::ofstream(out / "mine.txt") << "not a run's file";

    Result r = run(quick + " --check"); // the check refuses what the run would
    EXPECT_EQ(r.status, 2) << r.err;
    r = run(quick);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--restart " + out.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    // Bad input caught by the scene check, with --overwrite: the old run stays whole.
    r = run("--case dambreak-2d --set gravity=0 --overwrite --out " + out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(slurp(out / "config.toml"), config);
    EXPECT_TRUE(fs::exists(out / "snapshots" / "old_step.vtu"));

    r = run("--case dambreak-2d --set dx=0.0146 --set t_end=0.002 --overwrite --out " +
            out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(slurp(out / "config.toml").find("case = 'dambreak-2d'"), std::string::npos);
    EXPECT_FALSE(fs::exists(out / "snapshots" / "old_step.vtu")); // no old snapshot mixed in
    EXPECT_TRUE(fs::exists(out / "mine.txt"));                    // not the run's: left alone
}

TEST_F(SceneValidationTest, IndicesTheRunDidNotReachAreNullWithTheReason) {
    const fs::path out = dir_ / "run";
    ASSERT_EQ(
        run("--case dambreak-2d --set dx=0.0146 --set t_end=0.01 --out " + out.string()).status, 0);
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    for (const char* index :
         {"front_Z_at_T2", "front_error_max_koshizuka_oka", "front_error_max_martin_moyce"}) {
        ASSERT_TRUE(summary["indices"].contains(index)) << index;
        EXPECT_TRUE(summary["indices"][index].is_null()) << index;
        EXPECT_NE(summary["notes"][index].get<std::string>().find("raise t_end"),
                  std::string::npos);
    }
    EXPECT_FALSE(summary["indices"]["neighbour_rebuilds"].is_null());
    EXPECT_FALSE(summary["notes"].contains("neighbour_rebuilds"));

    const fs::path slump = dir_ / "slump";
    ASSERT_EQ(
        run("--case slump-mini-2d --set dx=0.004 --set t_end=0.01 --out " + slump.string()).status,
        0);
    const auto s = nlohmann::json::parse(slurp(slump / "summary.json"));
    EXPECT_EQ(s["indices"]["flow_stopped"], 0);
    EXPECT_TRUE(s["indices"]["flow_stop_s"].is_null());
    EXPECT_NE(s["notes"]["flow_stop_s"].get<std::string>().find("not stopped"), std::string::npos);
}

TEST_F(SceneValidationTest, MessagesNameWhatTheUserGave) {
    const fs::path out = dir_ / "run";
    expect_refused("bridging --tau0 -1 --out " + out.string(), {"--tau0"}, out);
    expect_refused("--case slump-mini-2d --seed -5 --out " + out.string(), {"--seed -5"}, out);
    const fs::path toml = dir_ / "nosuch.toml";
    std::ofstream(toml) << "case = 'nosuch'\n";
    expect_refused("--config " + toml.string() + " --out " + out.string(),
                   {toml.string(), "'case'", "nosuch"}, out);
    expect_refused("--case slump-mini-2d bridging --out " + out.string(), {"--case", "bridging"},
                   out);
    const fs::path garbage_run = dir_ / "garbage";
    fs::create_directories(garbage_run / "snapshots");
    std::ofstream(garbage_run / "snapshots.pvd")
        << "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" "
           "file=\"snapshots/a.vtu\"/></Collection></VTKFile>\n";
    std::ofstream(garbage_run / "snapshots" / "a.vtu") << "<\x01\xff\x7f garbage \x02>\n";
    const Result r = run("analyse " + garbage_run.string() + " --box 0:1,0:1,0:1");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const char c : r.err) { // printable ASCII and the final newline
        EXPECT_TRUE((c >= 0x20 && c < 0x7f) || c == '\n') << static_cast<int>(c);
    }
}

TEST_F(SceneValidationTest, PrintConfigShowsEachKeysRangeOrChoices) {
    const Result r = run("--case dambreak-2d --print-config");
    ASSERT_EQ(r.status, 0);
    const ecc::ParameterSchema schema =
        ecc::CaseRegistry::instance().find("dambreak-2d")->parameters();
    const ecc::ParameterSpec& dx = *schema.find("dx");
    EXPECT_NE(r.out.find(fmt::format("[{}]; range [{}, {}]", dx.unit, *dx.min, *dx.max)),
              std::string::npos)
        << r.out;
    const ecc::ParameterSpec& kernel = *schema.find("kernel");
    EXPECT_NE(r.out.find(fmt::format("; one of {}, {}", kernel.choices[0], kernel.choices[1])),
              std::string::npos);
    const Result help = run("--help");
    EXPECT_NE(help.out.find("5 internal error"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--print-config"), std::string::npos);
}

} // namespace
