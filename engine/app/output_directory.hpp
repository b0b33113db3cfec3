#pragma once
// The run directory given to --out: one that already holds a run is refused (its run is
// continued with --restart, or a fresh --out is given) unless --overwrite, which clears
// the old run's files before the new run writes its first.
#include <filesystem>

namespace ecc {

// True when `dir` holds a run: config.toml, summary.json, checkpoint.bin or snapshots/.
bool holds_run(const std::filesystem::path& dir);

// Throws InputError when `dir` holds a run and `overwrite` is false.
void check_output_directory(const std::filesystem::path& dir, bool overwrite);

// Removes the files and folders a run writes into `dir` (its config, summary, checkpoint,
// snapshots, monitors, tables, plots and analysis), leaving anything else. Throws
// OutputError naming the entry it cannot remove.
void clear_run_files(const std::filesystem::path& dir);

} // namespace ecc
