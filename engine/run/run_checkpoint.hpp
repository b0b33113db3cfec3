#pragma once
// The run loop's checkpoint, RUN_DIR/checkpoint.bin (io/checkpoint.hpp for the format):
// the solver's state (FlowSolver::save_state), the loop's own state (RunProgress), the
// snapshot index, the monitor rows written so far and the state of the case's per-step
// measurements. A restart (--restart RUN_DIR) rebuilds the scene from RUN_DIR/config.toml,
// reads this back and continues: every later step, snapshot and monitor row is then
// the one the uninterrupted run writes.
#include <cstdint>

#include "config/parameter_schema.hpp"
#include "core/phase_times.hpp"
#include "io/csv_table.hpp"
#include "io/pvd_index.hpp"
#include "run/flow_run.hpp"

namespace ecc {

// What the run loop carries from step to step besides the solver.
struct RunProgress {
    Real next_output = 0;          // the simulated time of the next snapshot, s
    bool output_is_current = true; // the current state is in the last snapshot and row
    std::uint64_t steps_at_last_row = 0;
    ViscousSolveStatistics solves_at_last_row;
    PhaseTimes output_times; // the output phase (the solver times the others)
};

// Writes RUN_DIR/checkpoint.bin atomically. `wall_time_s`: the run's wall time so far,
// earlier sessions included. Throws OutputError naming the path.
template <int D>
void write_run_checkpoint(const RunContext& context, const FlowSolver<D>& solver,
                          const RunProgress& progress, const PvdIndex& index,
                          const CsvTable& monitors, const FlowMeasurements<D>& measurements,
                          double wall_time_s);

// Restores everything write_run_checkpoint wrote into a solver and a loop set up afresh
// from the same configuration; sets context.earlier_wall_time_s. Throws InputError (one
// line, naming the file) for a checkpoint that is unreadable, corrupted, truncated, from
// another engine or format version, for another configuration, or for a case whose
// per-step measurements cannot be restored.
template <int D>
void read_run_checkpoint(RunContext& context, FlowSolver<D>& solver, RunProgress& progress,
                         PvdIndex& index, CsvTable& monitors,
                         const FlowMeasurements<D>& measurements);

} // namespace ecc
