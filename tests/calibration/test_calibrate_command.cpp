// `ecc_engine calibrate` as a user meets it (calibration.md, "How it is judged"): coarse,
// short mini-cone runs at a known truth give the "measured" spreads; the calibration
// recovers the truth within what its own tolerance allows; bad files and measurements out of
// the bounds' reach are refused in one line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_process_support.hpp"
#include "engine_run_support.hpp"

namespace ecc::test {
namespace {

namespace fs = std::filesystem;

// dx = 6 mm without fibres: about half a second a run in Release.
const std::string coarse = "--set dx=0.006 --set fibre_count=0";

// The spread of slump-mini-2d at a truth, run as a lab's test would be measured.
double measured_spread(const TempDir& scratch, const std::string& name, double tau_B, double mu_B,
                       double t_end) {
    const nlohmann::json summary = run_case_summary(
        scratch,
        fmt::format("--case slump-mini-2d {} --set tau_B={} --set mu_B={} --set t_end={}", coarse,
                    tau_B, mu_B, t_end),
        name);
    return summary["indices"]["spread_m"].get<double>();
}

fs::path write_file(const TempDir& scratch, const std::string& name, const std::string& text) {
    const fs::path path = scratch / name;
    std::ofstream(path) << text;
    return path;
}

nlohmann::json calibration_of(const fs::path& dir) {
    return nlohmann::json::parse(slurp(dir / "calibration.json"));
}

TEST(CalibrateCommand, RecoversAKnownYieldStressThroughAResolutionLadder) {
    const TempDir scratch;
    const double truth = 120;
    const double spread = measured_spread(scratch, "truth", truth, 17, 1.5);
    const fs::path file = write_file(scratch, "fit.toml",
                                     fmt::format(R"(
[[parameter]]
key = "tau_B"
lower = 40
upper = 400

[[measurement]]
case = "slump-mini-2d"
index = "spread_m"
value = {}
uncertainty = 0.001
set = {{ fibre_count = 0, t_end = 1.5 }}

[[resolution]]
set = {{ dx = 0.008 }}
[[resolution]]
set = {{ dx = 0.006 }}
)",
                                                 spread));
    const fs::path out = scratch / "fit";
    const Command c =
        run_engine(scratch, fmt::format("calibrate '{}' --out '{}'", file.string(), out.string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    const nlohmann::json fit = calibration_of(out);
    EXPECT_EQ(fit["status"], "converged");
    EXPECT_EQ(fit["method"], "bracketed root");
    ASSERT_EQ(fit["levels"].size(), 2u);
    const double value = fit["parameters"][0]["value"];
    const double error = fit["parameters"][0]["standard_error"];
    // Converged means |spread - measured| <= 0.1 uncertainty: at most 0.1 standard errors
    // from the truth, which the finest level shares (twice that for the curvature).
    EXPECT_LE(std::abs(value - truth), 0.2 * error) << fit.dump(2);
    EXPECT_GT(error, 0);
    EXPECT_LE(std::abs(fit["measurements"][0]["scaled_residual"].get<double>()), 0.1);
    // The coarse level's answer differs: that is the resolution's own spread.
    EXPECT_NE(fit["levels"][0]["values"]["tau_B"].get<double>(), value);
    // A decreasing index: the Jacobian's sign.
    EXPECT_LT(fit["jacobian"][0][0].get<double>(), 0);
    EXPECT_TRUE(fs::is_regular_file(out / "calibration.png"));

    // Run again: every run has ended, so nothing runs and the answer is the same.
    const Command again =
        run_engine(scratch, fmt::format("calibrate '{}' --out '{}'", file.string(), out.string()));
    ASSERT_EQ(again.exit_status, 0) << again.err;
    EXPECT_EQ(again.err.find("runs ("), std::string::npos) << again.err;
    EXPECT_EQ(calibration_of(out)["parameters"], fit["parameters"]);
}

TEST(CalibrateCommand, RecoversAKnownYieldStressAndViscosityTogether) {
    const TempDir scratch;
    const double tau_B = 120, mu_B = 17;
    // The spread early (viscosity matters) and later (the yield stress does). Early is
    // mid-collapse: on the implicit step the collapse is nearly over by 0.8 s (156 of the
    // 162 mm at 1.6 s). From that pair and the start below the fit stalled on mu_B's lower
    // bound, where both spreads move alike with either parameter (tau_B = 140 Pa there,
    // 2.5 uncertainties off).
    const double early = measured_spread(scratch, "early", tau_B, mu_B, 0.5);
    const double late = measured_spread(scratch, "late", tau_B, mu_B, 1.6);
    const fs::path file = write_file(scratch, "fit.toml",
                                     fmt::format(R"(
[[parameter]]
key = "tau_B"
lower = 60
upper = 300
start = 160
[[parameter]]
key = "mu_B"
lower = 5
upper = 60
start = 30

[[measurement]]
case = "slump-mini-2d"
index = "spread_m"
value = {}
uncertainty = 0.001
set = {{ fibre_count = 0, dx = 0.006, t_end = 0.5 }}
[[measurement]]
case = "slump-mini-2d"
index = "spread_m"
value = {}
uncertainty = 0.001
set = {{ fibre_count = 0, dx = 0.006, t_end = 1.6 }}
)",
                                                 early, late));
    const fs::path out = scratch / "fit";
    const Command c =
        run_engine(scratch, fmt::format("calibrate '{}' --out '{}'", file.string(), out.string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    const nlohmann::json fit = calibration_of(out);
    EXPECT_EQ(fit["method"], "bounded Levenberg-Marquardt");
    const double truths[] = {tau_B, mu_B};
    for (int k = 0; k < 2; ++k) {
        const double value = fit["parameters"][k]["value"];
        const double error = fit["parameters"][k]["standard_error"];
        // Both |r_i| <= 0.1: each parameter within 0.1 sqrt(2) of its standard error of the
        // truth, linearised (0.3 for the finite-difference Jacobian and the curvature).
        EXPECT_LE(std::abs(value - truths[k]), 0.3 * error) << fit.dump(2);
    }
    EXPECT_EQ(fit["jacobian"].size(), 2u);
    EXPECT_EQ(fit["jacobian"][0].size(), 2u);
}

// One line, exit 2; `written`: whether the refusal comes after runs (out of reach).
void expect_refused(const TempDir& scratch, const std::string& text,
                    const std::vector<std::string>& fragments, bool written = false) {
    const fs::path file = write_file(scratch, "bad.toml", text);
    const fs::path out = scratch / "bad";
    fs::remove_all(out);
    const Command c =
        run_engine(scratch, fmt::format("calibrate '{}' --out '{}'", file.string(), out.string()));
    EXPECT_EQ(c.exit_status, 2) << c.err;
    const std::string error_line = c.err.substr(c.err.find("ecc_engine: error"));
    EXPECT_EQ(line_count(error_line), 1u) << c.err;
    for (const std::string& fragment : fragments) {
        EXPECT_NE(error_line.find(fragment), std::string::npos) << c.err;
    }
    if (!written) {
        EXPECT_FALSE(fs::exists(out)) << c.err;
        EXPECT_EQ(line_count(c.err), 1u) << c.err;
    }
}

const std::string good_measurement = R"(
[[measurement]]
case = "slump-mini-2d"
index = "spread_m"
value = 0.2
uncertainty = 0.001
set = { fibre_count = 0, dx = 0.006, t_end = 1.5 }
)";

TEST(CalibrateCommand, RefusesBadFilesBeforeAnythingIsWritten) {
    const TempDir scratch;
    expect_refused(scratch,
                   "[[parameter]]\nkey = \"tau_B\"\nlower = 400\nupper = 40\n" + good_measurement,
                   {"bad.toml:1", "tau_B", "inverted"});
    expect_refused(scratch, "[[parameter]]\nkey = \"tau_B\"\nlower = 40\n" + good_measurement,
                   {"bad.toml:1", "upper"});
    expect_refused(scratch,
                   "[[parameter]]\nkey = \"tau_B\"\nlower = 40\nupper = 400\nstrat = 100\n" +
                       good_measurement,
                   {"bad.toml:5", "strat"});
    expect_refused(
        scratch, "[[parameter]]\nkey = \"no_such_key\"\nlower = 1\nupper = 2\n" + good_measurement,
        {"no_such_key", "slump-mini-2d"});
    expect_refused(scratch,
                   "[[parameter]]\nkey = \"tau_B\"\nlower = 40\nupper = 400\n"
                   "[[measurement]]\ncase = \"slump-mini-2d\"\nindex = \"R\"\nvalue = 1\n"
                   "uncertainty = 0.1\n",
                   {"bad.toml:5", "index 'R'", "spread_m"});
    expect_refused(scratch,
                   "[[parameter]]\nkey = \"tau_B\"\nlower = 40\nupper = 400\n"
                   "[[parameter]]\nkey = \"mu_B\"\nlower = 1\nupper = 40\n" +
                       good_measurement,
                   {"2 parameters", "measurements"});
}

TEST(CalibrateCommand, RefusesAMeasurementBeyondTheBoundsNamingTheBound) {
    const TempDir scratch;
    // 0.5 m: further than the mini cone spreads at any yield stress above 40 Pa.
    std::string text =
        "[[parameter]]\nkey = \"tau_B\"\nlower = 40\nupper = 400\n" + good_measurement;
    text.replace(text.find("value = 0.2"), 11, "value = 0.5");
    expect_refused(scratch, text, {"out of the reach of the bounds", "lower bound"}, true);
}

} // namespace
} // namespace ecc::test
