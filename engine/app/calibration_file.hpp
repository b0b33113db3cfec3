#pragma once
// The file `ecc_engine calibrate FILE.toml` reads (calibration.md): the parameters to fit,
// the measurements, the resolution ladder. docs/user-guide.md, "Calibration", shows one.
//
//   [[parameter]]     key, lower, upper, optional start
//   [[measurement]]   case, index, value, uncertainty, optional set = { key = value, ... }
//   [[resolution]]    optional set = { ... }: the ladder, coarse first; the last level's
//                     fit is the answer (none: one level at the cases' defaults)
//   [fit]             optional tolerance (in uncertainties, default 0.1),
//                     max_evaluations (a level, default 30)
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ecc {

struct CalibrationParameter {
    std::string key;
    double lower = 0;
    double upper = 0;
    std::optional<double> start;
    std::string where; // FILE:LINE, for messages
};

struct CalibrationMeasurement {
    std::string case_name;
    std::string index;
    double value = 0;
    double uncertainty = 0;
    std::vector<std::string> assignments; // its `set`, as key=value
    std::string where;
};

struct CalibrationPlan {
    std::vector<CalibrationParameter> parameters;
    std::vector<CalibrationMeasurement> measurements;
    std::vector<std::vector<std::string>> levels; // each level's `set`, as key=value
    double tolerance = 0.1;
    int max_evaluations = 30;
};

// Reads and checks the file's own shape: the tables and keys above, their types, bounds
// not inverted, a start inside them, uncertainties > 0, at least as many measurements as
// parameters. Throws InputError naming FILE:LINE and the key. The cases' keys and indices
// are checked by the command.
CalibrationPlan read_calibration_file(const std::filesystem::path& file);

} // namespace ecc
