#pragma once
// The sweep's table (calibration.md: "DIR/sweep.csv: one row per run: the varied keys,
// status, every index of the case, wall time"), read from each run's summary.json.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_plan.hpp"

namespace ecc::sweep {

struct Row {
    std::string run;                 // the point's directory name
    std::vector<std::string> values; // the varied keys' values, in --vary order
    std::string status;              // the summary's, "not run", or "failed (exit N)"
    std::map<std::string, std::optional<double>> indices; // null: not measured
    std::optional<double> wall_time_s;                    // the run's, restarts included
};

// A run directory's summary.json, if it holds a readable JSON object.
std::optional<nlohmann::json> read_summary(const std::filesystem::path& run_dir);

// The row of `point`, whose run directory is `run_dir`. `exit_status`: the run's child's, if
// it ran in this sweep; a status other than 0 (ok), 3 (stopped) or 130 (interrupted) means
// its summary, if any, is not this run's.
Row read_row(const Point& point, const std::filesystem::path& run_dir,
             std::optional<int> exit_status);

// The CSV text: run, the keys, status, every index of any row (by name), wall_time_s. An
// index a row lacks or did not measure is an empty cell. Text with a comma or a quote is
// quoted.
std::string table_csv(const std::vector<std::string>& keys, const std::vector<Row>& rows);

// A row as JSON and back, to send it from one process to another.
nlohmann::json to_json(const Row& row);
Row row_from_json(const nlohmann::json& j);

} // namespace ecc::sweep
