#pragma once
// Running a flow case: the step loop with its outputs (snapshots, monitors, progress, the
// summary) and the stop on instability. Cases supply the scene and what they measure.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "app/case_registry.hpp"
#include "solver/flow_scene.hpp"
#include "solver/flow_solver.hpp"
#include "solver/solver_settings.hpp"

namespace ecc {

// What a case measures: extra monitor columns (names with units) sampled at every output,
// an observer called after every step (for quantities that need the full time
// resolution), the indices it reports at the end, and a predicate checked after every step
// that ends the run early when true (the flow has stopped: measure/flow_stop.hpp). Each may
// be empty.
template <int D>
struct FlowMeasurements {
    std::vector<std::string> columns;
    std::function<std::vector<Real>(const FlowSolver<D>&)> sample;
    std::function<void(const FlowSolver<D>&)> after_step;
    std::function<void(const FlowSolver<D>&, RunSummary&)> finish;
    std::function<bool(const FlowSolver<D>&)> stop_when;
    // The state after_step accumulates, for checkpoints: save_state returns it, a restart
    // hands it to restore_state (solver/run_checkpoint.hpp). A case with after_step must
    // set both to be restartable.
    std::function<std::vector<Real>()> save_state;
    std::function<void(std::span<const Real>)> restore_state;
};

// Runs to settings.t_end. Writes snapshots/step_NNNNNN.vtu + snapshots.pvd every
// output_interval of simulated time, monitors.csv (time_s, dt_s, step, kinetic_energy_J,
// max_speed_m_s, dt_limit, with fibres their shape statistics, then the case's columns),
// with fibres fibres.csv (each fibre's shape at the end), and fills the summary. On instability
// it writes the offending state as snapshots/unstable_step_NNNNNN.vtu, logs the particle,
// and sets status "stopped: <reason>". Ends early, status "ok", once stop_when says so.
// Writes checkpoint.bin every checkpoint_interval_min of wall time and at the end; after
// a SIGINT / SIGTERM (app/interruption.hpp) it ends after the step with a checkpoint and a
// snapshot, status "interrupted". With context.restart it continues from checkpoint.bin.
template <int D>
void run_flow(RunContext& context, FlowScene<D> scene, const SolverSettings& settings,
              const FlowMeasurements<D>& measurements);

// The fluid and the boundary particles in one snapshot, with mu_eff and the shear rate.
template <int D>
void write_flow_snapshot(const std::filesystem::path& path, const FlowSolver<D>& solver);

} // namespace ecc
