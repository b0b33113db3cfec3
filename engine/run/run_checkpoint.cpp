#include "run/run_checkpoint.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "solver/viscous_statistics_io.hpp"

namespace ecc {

template <int D>
void write_run_checkpoint(const RunContext& context, const FlowSolver<D>& solver,
                          const RunProgress& progress, const PvdIndex& index,
                          const CsvTable& monitors, const FlowMeasurements<D>& measurements,
                          double wall_time_s) {
    CheckpointWriter out;
    solver.save_state(out);
    out.section("run");
    out.value(progress.next_output);
    out.value(static_cast<std::uint8_t>(progress.output_is_current));
    out.value(progress.steps_at_last_row);
    save_statistics(out, progress.solves_at_last_row);
    out.value(progress.output_times.seconds(Phase::output));
    out.value(wall_time_s);
    out.section("snapshots");
    out.value(static_cast<std::uint64_t>(index.size()));
    for (const PvdIndex::Entry& e : index.entries()) {
        out.value(e.time_s);
        out.text(e.file);
    }
    out.section("monitors");
    out.value(static_cast<std::uint64_t>(monitors.columns().size()));
    const std::span<const double> values = monitors.values();
    out.array(values);
    out.section("measurements");
    std::vector<Real> state;
    if (measurements.save_state) {
        measurements.save_state(state);
    }
    out.array(std::span<const Real>(state));
    write_checkpoint(context.out_dir / checkpoint_file_name, case_hash(context.config.to_toml()),
                     out);
}

template <int D>
void read_run_checkpoint(RunContext& context, FlowSolver<D>& solver, RunProgress& progress,
                         PvdIndex& index, CsvTable& monitors,
                         const FlowMeasurements<D>& measurements) {
    if (measurements.after_step && !measurements.restore_state) {
        throw InputError(fmt::format("--restart {}: case '{}' keeps per-step measurements that "
                                     "a checkpoint cannot restore yet",
                                     context.out_dir.string(), context.config.case_name()));
    }
    CheckpointReader in = read_checkpoint(context.out_dir / checkpoint_file_name,
                                          case_hash(context.config.to_toml()));
    solver.restore_state(in);
    in.section("run");
    progress.next_output = in.value<Real>();
    progress.output_is_current = in.value<std::uint8_t>() != 0;
    progress.steps_at_last_row = in.value<std::uint64_t>();
    progress.solves_at_last_row = restore_statistics(in);
    progress.output_times = PhaseTimes{};
    progress.output_times.add(Phase::output, in.value<double>());
    context.earlier_wall_time_s = in.value<double>();
    in.section("snapshots");
    const auto snapshots = in.value<std::uint64_t>();
    index = PvdIndex{};
    // A checkpoint restarted away from its snapshots (copied on its own, as
    // scripts/validation-relay.sh carries it to another machine) indexes only the
    // snapshots that are there, so that snapshots.pvd opens.
    std::uint64_t missing = 0;
    for (std::uint64_t k = 0; k < snapshots; ++k) {
        const auto time = in.value<double>();
        const std::string file = in.text();
        if (std::filesystem::exists(context.out_dir / file)) {
            index.add(time, file);
        } else {
            ++missing;
        }
    }
    if (missing > 0) {
        spdlog::warn("--restart {}: {} of the run's {} earlier snapshots are not there; "
                     "snapshots.pvd lists the others",
                     context.out_dir.string(), missing, snapshots);
    }
    in.section("monitors");
    if (in.value<std::uint64_t>() != monitors.columns().size()) {
        in.mismatch("its monitors have other columns (it does not match this case)");
    }
    AlignedVector<double> values;
    in.array(values);
    const std::size_t columns = monitors.columns().size();
    if (values.size() % columns != 0) {
        in.mismatch("its monitor rows are incomplete (corrupted state)");
    }
    monitors = CsvTable(monitors.columns());
    for (std::size_t at = 0; at < values.size(); at += columns) {
        monitors.add_row(std::span<const double>(values.data() + at, columns));
    }
    in.section("measurements");
    AlignedVector<Real> state;
    in.array(state);
    MeasureStateReader reader(std::span<const Real>(state.data(), state.size()));
    if (measurements.restore_state) {
        try {
            measurements.restore_state(reader);
        } catch (const InputError& e) {
            in.mismatch(fmt::format("{} (corrupted state)", e.what()));
        }
    }
    if (!reader.finished()) {
        in.mismatch("its measurement state is longer than this case's (corrupted state)");
    }
    in.finish();
}

template void write_run_checkpoint<2>(const RunContext&, const FlowSolver<2>&, const RunProgress&,
                                      const PvdIndex&, const CsvTable&, const FlowMeasurements<2>&,
                                      double);
template void write_run_checkpoint<3>(const RunContext&, const FlowSolver<3>&, const RunProgress&,
                                      const PvdIndex&, const CsvTable&, const FlowMeasurements<3>&,
                                      double);
template void read_run_checkpoint<2>(RunContext&, FlowSolver<2>&, RunProgress&, PvdIndex&,
                                     CsvTable&, const FlowMeasurements<2>&);
template void read_run_checkpoint<3>(RunContext&, FlowSolver<3>&, RunProgress&, PvdIndex&,
                                     CsvTable&, const FlowMeasurements<3>&);

} // namespace ecc
