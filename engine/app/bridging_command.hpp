#pragma once
// `ecc_engine bridging`: the random-population material law sigma(delta) of bridging.md
// section 3, written to <out_dir>/bridging_curve.csv and <out_dir>/summary.json.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ecc {

struct BridgingCommandOptions {
    double vf = 0.02;
    double theta_min_deg = 0.0;
    double theta_max_deg = 90.0;
    std::string dist = "uniform"; // "uniform" or "sin"
    std::filesystem::path out_dir;
    // Interface overrides; all four are required for a V_f outside the table (0.001, 0.005,
    // 0.02), any of them overrides the tabulated value otherwise.
    std::optional<double> tau0_Pa;
    std::optional<double> G_d_J_per_m2;
    std::optional<double> snubbing;
    std::optional<double> slip_hardening;
};

struct AngleRangeDeg {
    double min = 0.0;
    double max = 90.0;
};

// Parses "MIN:MAX" in degrees (e.g. "0:90"); throws InputError naming --angles.
AngleRangeDeg parse_angle_range(std::string_view text);

// Computes the law and writes the files. Throws InputError (naming the option) for bad
// options before anything is written, OutputError when a file cannot be written.
// Returns 0.
int run_bridging_command(const BridgingCommandOptions& opts);

} // namespace ecc
