#pragma once
// PNG plots of a command's CSV outputs, drawn by the matplotlib scripts in scripts/ (a flow
// run's monitors, the sections analysis, the bridging law: bridging.md section 3 "plots of
// these (PNG)"). Plots are a convenience, the CSVs are the record: when the
// interpreter, matplotlib or the script fails, one warning line is logged and the run goes on.
#include <filesystem>
#include <string_view>

namespace ecc {

// Runs `<python> <scripts dir>/<script> <dir>` (the interpreter and the scripts directory are
// fixed at build time: ECC_PLOT_PYTHON, ECC_SCRIPTS_DIR). Returns whether it succeeded.
// The interpreter runs as a child in its own process group, so that stop_plotting() can end it.
bool draw_plots(std::string_view script, const std::filesystem::path& dir);

// Kills the plotting child (its whole process group) if one is running and waits for it.
// Async-signal-safe: for a signal handler that exits the process (run/interruption.cpp).
void stop_plotting();

} // namespace ecc
