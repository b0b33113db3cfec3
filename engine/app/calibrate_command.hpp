#pragma once
// `ecc_engine calibrate FILE.toml` (calibration.md): fits case keys (tau_B, mu_B, the wall
// law) to a lab's measured indices. One parameter and one measurement: a bracketed root,
// started from the exact heap's value where the case has one; otherwise bounded
// Levenberg-Marquardt. Each level of the resolution ladder starts from the coarser one's
// fit. Every evaluation is an ordinary run directory under DIR/runs/, run as the sweep
// runs them (jobs x threads, resumable); DIR/calibration.json and DIR/calibration.png.
#include <filesystem>
#include <optional>

namespace ecc {

struct CalibrateOptions {
    std::filesystem::path file;
    std::optional<int> jobs;
    std::optional<int> threads;
    std::filesystem::path out_dir;
};

// Returns 0 when the fit converged at every level, 3 when it did not or a run did not end
// ok (calibration.json says which), 130 when interrupted (rerun the same command to go on).
// Throws InputError for a bad file, a key or index the case lacks, a measurement out of
// the reach of the bounds.
int run_calibrate_command(const CalibrateOptions& options);

} // namespace ecc
