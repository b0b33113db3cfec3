#pragma once
// One run of a sweep or a calibration as the child process that makes it (sweep/run_pool.hpp):
// a fresh run into its directory, or the continuation of one that was interrupted.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/run_pool.hpp"

namespace ecc::sweep {

struct RunSpec {
    std::string case_name;
    std::optional<std::filesystem::path> config_file;
    std::vector<std::string> assignments; // --set key=value, in order
    std::filesystem::path dir;            // the run directory (it must exist: run.log goes there)
    int threads = 1;
};

// `--restart DIR` when DIR holds a checkpoint (an interrupted run); else a fresh run into DIR,
// with `--overwrite` when an attempt that never wrote a checkpoint left files there. The
// child's stdout and stderr go to DIR/run.log.
Job job_for(const RunSpec& spec);

// Creates a run's directory (and its parents); throws OutputError naming it.
void create_run_directory(const std::filesystem::path& dir);

// Whether the run in `dir` has ended for good: its summary says "ok", or "stopped: ..."
// (unstable: a rerun would stop again).
bool run_has_ended(const std::filesystem::path& dir);

} // namespace ecc::sweep
