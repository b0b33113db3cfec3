#include "run/flow_run.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "fibres/fibre_statistics.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_table.hpp"
#include "io/particle_snapshot.hpp"
#include "io/pvd_index.hpp"
#include "io/run_summary.hpp"
#include "run/interruption.hpp"
#include "run/progress_rate.hpp"
#include "run/run_checkpoint.hpp"
#include "solver/scene_check.hpp"

namespace ecc {

namespace {

template <int D>
std::pair<Real, Real> kinetic_energy_and_max_speed(const Particles& p) {
    Real energy = 0, max_speed2 = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        Real v2 = 0;
        for (int d = 0; d < D; ++d) {
            v2 += p.v[d][a] * p.v[d][a];
        }
        energy += 0.5 * p.mass[a] * v2;
        max_speed2 = std::max(max_speed2, v2);
    }
    return {energy, std::sqrt(max_speed2)};
}

} // namespace

template <int D>
void write_flow_snapshot(const std::filesystem::path& path, const FlowSolver<D>& solver) {
    const Particles& fluid = solver.fluid();
    const BoundaryParticles& walls = solver.scene().walls;
    Particles out(D);
    out.reserve(fluid.size() + walls.size());
    for (std::size_t a = 0; a < fluid.size(); ++a) {
        Real x[D];
        for (int d = 0; d < D; ++d) {
            x[d] = fluid.x[d][a];
        }
        const ParticleIndex i =
            out.add(fluid.kind[a], x, fluid.rho[a], fluid.mass[a], fluid.fibre_id[a]);
        for (int d = 0; d < D; ++d) {
            out.v[d][i] = fluid.v[d][a];
        }
        out.p[i] = fluid.p[a];
    }
    out.links = fluid.links; // the fluid comes first, so its indices stay valid
    walls.append_to(out, solver.settings().material.density, 0.0);
    std::vector<Real> mu(out.size(), 0.0), gdot(out.size(), 0.0);
    std::copy(solver.fields().mu_eff.begin(), solver.fields().mu_eff.end(), mu.begin());
    std::copy(solver.fields().shear_rate.begin(), solver.fields().shear_rate.end(), gdot.begin());
    write_particle_snapshot(path, out, {{"mu_eff", mu}, {"shear_rate", gdot}});
}

template <int D>
void run_flow(RunContext& context, FlowScene<D> scene, const SolverSettings& settings,
              const FlowMeasurements<D>& measurements) {
    RunSummary& summary = context.summary;
    summary.dimension = D;
    summary.dx = settings.dx;
    summary.h = settings.h;
    summary.particles = count_particles(scene.fluid);
    summary.particles.boundary = scene.walls.size();
    check_flow_scene<D>(scene, settings); // the validation stage: nothing is written yet
    FlowSolver<D> solver(std::move(scene), settings);
    if (context.check_only) {
        return;
    }
    context.open_output();

    const std::filesystem::path snapshots = context.out_dir / "snapshots";
    create_output_directory(snapshots);
    PvdIndex index;
    std::vector<std::string> columns = {"time_s",           "dt_s",          "step",
                                        "kinetic_energy_J", "max_speed_m_s", "dt_limit"};
    const bool with_fibres = !solver.fluid().links.empty();
    if (with_fibres) { // the fibres' shape over time (bridging.md section 1)
        const auto fibre_columns = fibre_monitor_columns();
        columns.insert(columns.end(), fibre_columns.begin(), fibre_columns.end());
    }
    const bool implicit = settings.implicit_viscosity;
    if (implicit) { // CG iterations per step since the last row, the last step's residual
        columns.insert(columns.end(), {"cg_iterations", "cg_relative_residual"});
    }
    columns.insert(columns.end(), measurements.columns.begin(), measurements.columns.end());
    CsvTable monitors(columns);
    RunProgress progress;
    auto snapshot = [&](const std::string& prefix) {
        ScopedPhase timed(progress.output_times, Phase::output);
        const std::string name = fmt::format("{}step_{:06d}.vtu", prefix, solver.steps());
        write_flow_snapshot(snapshots / name, solver);
        index.add(solver.time(), std::filesystem::path("snapshots") / name);
        index.write(context.out_dir / "snapshots.pvd");
    };
    auto record = [&] {
        ScopedPhase timed(progress.output_times, Phase::output);
        const auto [energy, speed] = kinetic_energy_and_max_speed<D>(solver.fluid());
        std::vector<double> row = {
            solver.time(), solver.dt(), static_cast<double>(solver.steps()),
            energy,        speed,       static_cast<double>(solver.limited_by())};
        if (with_fibres) {
            const auto shape = fibre_monitor_values(fibre_shape_report(solver.fluid()).statistics);
            row.insert(row.end(), shape.begin(), shape.end());
        }
        if (implicit) {
            const ViscousSolveStatistics& solves = solver.viscous_solve_statistics();
            const std::uint64_t steps = solver.steps() - progress.steps_at_last_row;
            row.push_back(steps == 0 ? 0.0
                                     : static_cast<double>(solves.iterations -
                                                           progress.solves_at_last_row.iterations) /
                                           static_cast<double>(steps));
            row.push_back(solves.step_relative_residual);
            progress.solves_at_last_row = solves;
            progress.steps_at_last_row = solver.steps();
        }
        if (measurements.sample) {
            const auto extra = measurements.sample(solver);
            row.insert(row.end(), extra.begin(), extra.end());
        }
        monitors.add_row(row);
        monitors.write(context.out_dir / "monitors.csv");
    };

    const auto start = std::chrono::steady_clock::now();
    auto last_progress = start;
    auto last_checkpoint = start;
    const double checkpoint_interval_s = 60 * context.config.real("checkpoint_interval_min");
    auto checkpoint = [&] {
        ScopedPhase timed(progress.output_times, Phase::output);
        const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
        write_run_checkpoint<D>(context, solver, progress, index, monitors, measurements,
                                context.earlier_wall_time_s + wall.count());
    };
    // The run announces itself once its inputs are read and checked, so that a refused
    // case or checkpoint leaves one line on stderr: the error.
    if (context.restart) {
        read_run_checkpoint<D>(context, solver, progress, index, monitors, measurements);
        spdlog::info("case {}: running into {}, restarted from {} at step {}, t = {:.6g} s",
                     context.config.case_name(), context.out_dir.string(), checkpoint_file_name,
                     solver.steps(), solver.time());
    } else {
        spdlog::info("case {}: running into {}", context.config.case_name(),
                     context.out_dir.string());
        snapshot("");
        record();
        progress.next_output = settings.output_interval;
    }
    const ProgressRate rate(solver.time(), solver.steps());
    while (solver.time() < settings.t_end * (1 - 1e-12)) {
        solver.step();
        progress.output_is_current = false;
        if (const auto problem = solver.check_stability()) {
            spdlog::error("step {}, t = {:.6g} s: {}: {}", solver.steps(), solver.time(),
                          problem->reason, problem->detail);
            summary.status = "stopped: " + problem->reason;
            snapshot("unstable_");
            break;
        }
        if (measurements.after_step) {
            measurements.after_step(solver);
        }
        if (solver.time() >= progress.next_output * (1 - 1e-12)) {
            snapshot("");
            record();
            progress.output_is_current = true;
            while (progress.next_output <= solver.time() * (1 + 1e-12)) {
                progress.next_output += settings.output_interval;
            }
        }
        if (measurements.stop_when && measurements.stop_when(solver)) {
            spdlog::info("t = {:.4g} s: the flow has stopped; the run ends", solver.time());
            break;
        }
        const auto now = std::chrono::steady_clock::now();
        if (now - last_progress > std::chrono::seconds(5)) {
            last_progress = now;
            const double wall = std::chrono::duration<double>(now - start).count();
            spdlog::info("t = {:.4g} / {:.4g} s, {:.1f} steps/s, dt = {:.3g} s ({}), ETA {:.0f} s",
                         solver.time(), settings.t_end, rate.steps_per_s(solver.steps(), wall),
                         solver.dt(), to_string(solver.limited_by()),
                         rate.eta_s(solver.time(), settings.t_end, wall));
        }
        if (interruption_requested()) {
            spdlog::warn("step {}, t = {:.6g} s: interrupted; writing a checkpoint and a snapshot",
                         solver.steps(), solver.time());
            summary.status = "interrupted";
            break;
        }
        if (checkpoint_interval_s > 0 &&
            std::chrono::duration<double>(now - last_checkpoint).count() >= checkpoint_interval_s) {
            last_checkpoint = now;
            checkpoint();
        }
    }
    if (summary.status == "interrupted") {
        checkpoint(); // first: the restart continues the uninterrupted run's index and rows
        snapshot("interrupted_");
    } else if (summary.status == "ok") {
        if (!progress.output_is_current) {
            snapshot("");
            record();
            progress.output_is_current = true;
        }
        checkpoint();
    }
    summary.phases = solver.phase_times();
    summary.phases.add(Phase::output, progress.output_times.seconds(Phase::output));
    for (std::size_t k = 0; k < phase_count; ++k) {
        const auto phase = static_cast<Phase>(k);
        spdlog::info("phase {:<16} {:10.3f} s  {:5.1f} %", to_string(phase),
                     summary.phases.seconds(phase),
                     100 * summary.phases.seconds(phase) / summary.phases.total());
    }
    summary.steps = solver.steps();
    summary.simulated_time_s = solver.time();
    summary.indices["neighbour_rebuilds"] = static_cast<double>(solver.neighbour_rebuilds());
    if (implicit) {
        const ViscousSolveStatistics& solves = solver.viscous_solve_statistics();
        summary.indices["cg_iterations_mean"] =
            solver.steps() == 0
                ? 0.0
                : static_cast<double>(solves.iterations) / static_cast<double>(solver.steps());
        summary.indices["cg_iterations_max"] = solves.max_iterations;
        summary.indices["cg_relative_residual_max"] = solves.max_relative_residual;
        summary.indices["cg_failures"] = static_cast<double>(solves.failures);
    }
    if (settings.pressure_solver == PressureSolver::implicit) {
        const PressureSolveStatistics& solves = solver.pressure_solve_statistics();
        summary.indices["pressure_iterations_mean"] =
            solver.steps() == 0
                ? 0.0
                : static_cast<double>(solves.iterations) / static_cast<double>(solver.steps());
        summary.indices["pressure_iterations_max"] = solves.max_iterations;
        summary.indices["pressure_density_error_max"] = solves.max_density_error;
        summary.indices["pressure_failures"] = static_cast<double>(solves.failures);
    }
    summary.indices["dt_mean_s"] =
        solver.steps() == 0 ? 0.0 : solver.time() / static_cast<double>(solver.steps());
    if (with_fibres) { // each fibre's shape at the end, and the means
        const FibreShapeReport report = fibre_shape_report(solver.fluid());
        fibre_shape_table(report).write(context.out_dir / "fibres.csv");
        summary.indices["fibre_bending_ratio_mean"] = report.statistics.bending_ratio_mean;
        summary.indices["fibre_end_to_end_ratio_mean"] = report.statistics.end_to_end_ratio_mean;
    }
    if (measurements.finish && summary.status == "ok") {
        measurements.finish(solver, summary);
    }
}

template void run_flow<2>(RunContext&, FlowScene<2>, const SolverSettings&,
                          const FlowMeasurements<2>&);
template void run_flow<3>(RunContext&, FlowScene<3>, const SolverSettings&,
                          const FlowMeasurements<3>&);
template void write_flow_snapshot<2>(const std::filesystem::path&, const FlowSolver<2>&);
template void write_flow_snapshot<3>(const std::filesystem::path&, const FlowSolver<3>&);

} // namespace ecc
