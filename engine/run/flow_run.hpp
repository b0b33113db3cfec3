#pragma once
// Running a flow case: the step loop with its outputs (snapshots, monitors, progress, the
// summary) and the stop on instability. Cases supply the scene and what they measure.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "measure/measure_state.hpp"
#include "run/run_context.hpp"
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
    // The state after_step accumulates, for checkpoints (run/run_checkpoint.hpp):
    // save_state appends it, a restart hands it back to restore_state in the same order
    // (measure/measure_state.hpp). A case with after_step must set both to be restartable.
    std::function<void(std::vector<Real>&)> save_state;
    std::function<void(MeasureStateReader&)> restore_state;
};

// Adds `observe` to be called after every step, behind any after_step already set, with
// the hooks that save and restore the state it accumulates (appended behind the earlier
// observers' state). An observer without restore hooks, earlier or now, leaves the whole
// chain without them: a restart then refuses the case rather than lose its state.
template <int D>
void add_step_observer(FlowMeasurements<D>& m, std::function<void(const FlowSolver<D>&)> observe,
                       std::function<void(std::vector<Real>&)> save,
                       std::function<void(MeasureStateReader&)> restore) {
    const bool restorable = (!m.after_step || m.restore_state) && save && restore;
    if (m.after_step) {
        m.after_step = [earlier = m.after_step,
                        observe = std::move(observe)](const FlowSolver<D>& solver) {
            earlier(solver);
            observe(solver);
        };
    } else {
        m.after_step = std::move(observe);
    }
    if (!restorable) {
        m.save_state = nullptr;
        m.restore_state = nullptr;
        return;
    }
    if (m.save_state) {
        m.save_state = [earlier = m.save_state, save = std::move(save)](std::vector<Real>& state) {
            earlier(state);
            save(state);
        };
        m.restore_state = [earlier = m.restore_state,
                           restore = std::move(restore)](MeasureStateReader& state) {
            earlier(state);
            restore(state);
        };
    } else {
        m.save_state = std::move(save);
        m.restore_state = std::move(restore);
    }
}

// First checks the scene (solver/scene_check.hpp) and builds the solver; returns there
// with context.check_only, else calls context.open_output() before its first output.
// Runs to settings.t_end. Writes snapshots/step_NNNNNN.vtu + snapshots.pvd every
// output_interval of simulated time, monitors.csv (time_s, dt_s, step, kinetic_energy_J,
// max_speed_m_s, dt_limit, with fibres their shape statistics, then the case's columns),
// with fibres fibres.csv (each fibre's shape at the end), and fills the summary. On instability
// it writes the offending state as snapshots/unstable_step_NNNNNN.vtu, logs the particle,
// and sets status "stopped: <reason>". Ends early, status "ok", once stop_when says so.
// Writes checkpoint.bin every checkpoint_interval_min of wall time and at the end; after
// a SIGINT / SIGTERM (run/interruption.hpp) it ends after the step with a checkpoint and a
// snapshot, status "interrupted". With context.restart it continues from checkpoint.bin.
template <int D>
void run_flow(RunContext& context, FlowScene<D> scene, const SolverSettings& settings,
              const FlowMeasurements<D>& measurements);

// The fluid and the boundary particles in one snapshot, with mu_eff and the shear rate.
template <int D>
void write_flow_snapshot(const std::filesystem::path& path, const FlowSolver<D>& solver);

} // namespace ecc
