#pragma once
// The run driver: from a parsed command line to a finished run directory. It resolves
// the case's configuration (defaults < --config file < --set), checks all of it (the
// keys, then the scene the case builds from them: solver/scene_check.hpp) before anything
// is written, runs the case, and writes the resolved config and the summary.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ecc {

struct RunRequest {
    std::string case_name; // empty: taken from the config file
    std::optional<std::filesystem::path> config_file;
    std::vector<std::string> assignments; // --set key=value, in order
    std::optional<std::int64_t> seed;     // --seed, overrides the `seed` key
    std::optional<std::filesystem::path> out_dir;
    int threads = 1;
    bool print_config_only = false; // --print-config: show, do not run
    bool check_only = false;        // --check: validate and build the scene, write nothing
    bool overwrite = false;         // --overwrite: replace the run in out_dir
    // --restart RUN_DIR: continue the run in RUN_DIR from its checkpoint.bin, with its
    // config.toml (the case and every other input come from there).
    std::optional<std::filesystem::path> restart_dir;
};

// Returns the process exit status. Throws InputError / OutputError for the caller to
// report (the caller owns the one-line message format).
int run_case(const RunRequest& request);

// Checks a run's inputs and scene as --check does, before a sweep or a calibration writes
// anything: throws InputError as run_case would; logs only warnings.
void check_run(RunRequest request);

// The run directory when --out is not given: runs/<case>-<UTC timestamp>/.
std::filesystem::path default_run_directory(const std::string& case_name);

} // namespace ecc
