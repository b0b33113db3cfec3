// `ecc_engine bridging`: files written, values, and bad options.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/bridging_command.hpp"
#include "core/error.hpp"

namespace {

std::filesystem::path fresh_directory(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("ecc_bridging_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    return dir;
}

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(BridgingCommand, WritesTheCurveAndTheSummary) {
    ecc::BridgingCommandOptions opts;
    opts.out_dir = fresh_directory("ok");
    ASSERT_EQ(ecc::run_bridging_command(opts), 0);
    const nlohmann::json summary = nlohmann::json::parse(read(opts.out_dir / "summary.json"));
    EXPECT_EQ(summary["status"], "ok");
    EXPECT_EQ(summary["inputs"]["vf"], 0.02);
    EXPECT_EQ(summary["inputs"]["dist"], "uniform");
    const double peak = summary["peak_stress_Pa"];
    const double at = summary["delta_at_peak_m"];
    // A PVA-ECC with 2 % fibres bridges a few MPa at ~0.1 mm (bridging.md section 3).
    EXPECT_GT(peak, 1e6);
    EXPECT_LT(peak, 20e6);
    EXPECT_GT(at, 10e-6);
    EXPECT_LT(at, 1e-3);
    std::istringstream csv(read(opts.out_dir / "bridging_curve.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "delta_m,sigma_Pa");
    double max_sigma = 0.0;
    int rows = 0;
    while (std::getline(csv, line)) {
        const auto comma = line.find(',');
        max_sigma = std::max(max_sigma, std::stod(line.substr(comma + 1)));
        ++rows;
    }
    EXPECT_EQ(rows, 2501);
    EXPECT_DOUBLE_EQ(max_sigma, peak); // shortest round-trip formatting keeps every digit
    std::filesystem::remove_all(opts.out_dir);
}

void expect_input_error(const ecc::BridgingCommandOptions& opts, const std::string& option) {
    try {
        ecc::run_bridging_command(opts);
        ADD_FAILURE() << "no InputError for " << option;
    } catch (const ecc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(option), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
}

TEST(BridgingCommand, RejectsBadOptionsNamingThem) {
    ecc::BridgingCommandOptions base;
    base.out_dir = fresh_directory("bad");
    auto opts = base;
    opts.vf = 0.03;
    expect_input_error(opts, "--vf");
    opts = base;
    opts.theta_max_deg = 95;
    expect_input_error(opts, "--angles");
    opts = base;
    opts.theta_min_deg = 60;
    opts.theta_max_deg = 30;
    expect_input_error(opts, "--angles");
    opts = base;
    opts.theta_min_deg = -1;
    expect_input_error(opts, "--angles");
    opts = base;
    opts.dist = "gauss";
    expect_input_error(opts, "--dist");
    EXPECT_FALSE(std::filesystem::exists(base.out_dir)); // nothing written
}

TEST(BridgingCommand, OffTableVolumeFractionNeedsAllInterfaceParameters) {
    ecc::BridgingCommandOptions opts;
    opts.out_dir = fresh_directory("offtable");
    opts.vf = 0.015;
    opts.tau0_Pa = 1.4e6;
    opts.G_d_J_per_m2 = 1.1;
    opts.snubbing = 0.2;
    expect_input_error(opts, "--vf");
    opts.slip_hardening = 0.59;
    EXPECT_EQ(ecc::run_bridging_command(opts), 0);
    const nlohmann::json summary = nlohmann::json::parse(read(opts.out_dir / "summary.json"));
    EXPECT_EQ(summary["inputs"]["tau0_Pa"], 1.4e6);
    std::filesystem::remove_all(opts.out_dir);
}

TEST(BridgingCommand, ParsesAngleRanges) {
    const ecc::AngleRangeDeg r = ecc::parse_angle_range("30:90");
    EXPECT_EQ(r.min, 30.0);
    EXPECT_EQ(r.max, 90.0);
    EXPECT_EQ(ecc::parse_angle_range("0.5:12.25").max, 12.25);
    EXPECT_THROW(ecc::parse_angle_range("0-90"), ecc::InputError);
    EXPECT_THROW(ecc::parse_angle_range("a:90"), ecc::InputError);
    EXPECT_THROW(ecc::parse_angle_range("0:"), ecc::InputError);
}

} // namespace
