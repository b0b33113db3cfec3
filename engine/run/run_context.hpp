#pragma once
// What a run is given by the application above it (app/run_driver.cpp): the run loop
// (run/flow_run.hpp) and the cases read it; nothing here reaches into the application.
#include <filesystem>
#include <functional>

#include "config/config.hpp"
#include "io/run_summary.hpp"

namespace ecc {

// What a case's run function is given: its resolved configuration, the directory it
// writes into, and the summary it fills (indices, counts, steps, status).
struct RunContext {
    const Config& config;
    std::filesystem::path out_dir;
    int threads;
    RunSummary& summary;
    bool restart = false;           // continue from out_dir's checkpoint (--restart)
    double earlier_wall_time_s = 0; // a restart: the run's wall time before it
    // The validation stage: a case builds its scene and checks it (solver/scene_check.hpp)
    // before it writes anything; with check_only (--check) it returns there.
    bool check_only = false;
    // Creates out_dir (and a new run's config.toml): a case calls it once its scene is
    // checked, before its first output.
    std::function<void()> open_output = {};
};

} // namespace ecc
