#pragma once
// `ecc_engine sweep` (calibration.md): a case run at every point of the --vary lists, each
// an ordinary run directory under the sweep's, `jobs` runs at a time with `threads` each;
// resumable; DIR/sweep.csv and DIR/sweep.png. Under mpirun the ranks share the points.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ecc {

struct SweepOptions {
    std::string case_name;
    std::vector<std::string> vary; // KEY=V1,V2,...
    bool zip = false;
    std::optional<std::filesystem::path> config_file;
    std::vector<std::string> assignments; // --set, for every point
    std::optional<int> jobs;
    std::optional<int> threads;
    std::filesystem::path out_dir;
};

// Runs (or resumes) the sweep. Returns 0 when every run ended ok, 3 when one did not (the
// table says which), 130 when interrupted. Throws InputError before anything is written for
// bad options and for any point the case refuses.
int run_sweep_command(const SweepOptions& options);

} // namespace ecc
