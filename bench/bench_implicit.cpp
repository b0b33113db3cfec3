// The implicit viscous step against the explicit one, per predictor-corrector step, on
// DualSPHysics's 3D dam break scene (cases/dambreak_3d_scene.hpp) filled with fresh ECC
// (the Cross model, mu_0 = 1000 mu_B = 17000 Pa s, nu_w = 0.2), at about 2e4 and 5e4
// particles (dp scaled from 8.5 mm), 2 threads, after 5 warm-up steps from rest:
//   ExplicitStep/form: 0 the stress divergence, 1 the pair form (explicit viscous dt limit);
//   ImplicitStep: the pair form by backward Euler (acoustic dt).
//   ImplicitPressureStep: the implicit incompressible step (incompressible.md; the
//   incremental splitting, the workability cases' default), dt forced to dt_us: 740 us is
//   the workability cases' acceleration bound in the U-box, 2470 us its bound at
//   acceleration_cfl = 0.1 (perf/incompressible/README.md), where the pressure solve's
//   Jacobi-PCG count doubles: the baseline for a multigrid preconditioner.
// Counters: particles, dt_s (the step's dt), simulated_s_per_wall_s (dt over the step's wall
// time: the figure that matters), cg_iterations_per_step (both solves),
// viscous_solve_share (of the step's wall time); for the implicit pressure also
// pressure_iterations_per_step and pressure_solve_share.
#include <cmath>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "cases/dambreak_3d_scene.hpp"
#include "solver/flow_solver.hpp"

namespace {

using namespace ecc;

SolverSettings ecc_settings(std::int64_t particles, bool pair_form, bool implicit) {
    ParameterSchema schema;
    add_solver_parameters(schema, dambreak_3d_defaults());
    Config config("dambreak-3d", schema);
    const Real dp = 0.0085 * std::cbrt(171000.0 / static_cast<double>(particles));
    config.apply_assignment("dx=" + std::to_string(dp));
    SolverSettings s = read_solver_settings(config, 3);
    s.rheology = RheologyModel::cross;
    s.material = RheologyParameters{}; // fresh ECC (model.md section 1)
    s.wall_viscosity = 0.2;
    s.viscous_form = pair_form ? ViscousForm::pair : ViscousForm::stress_divergence;
    s.implicit_viscosity = implicit;
    return s;
}

void run_steps(benchmark::State& state, const SolverSettings& s) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    FlowSolver<3> solver(dambreak_3d_scene(s), s);
    for (int k = 0; k < 5; ++k) {
        solver.step();
    }
    const double solve_before = solver.phase_times().seconds(Phase::viscous_solve);
    const double total_before = solver.phase_times().total();
    const std::uint64_t iterations_before = solver.viscous_solve_statistics().iterations;
    const double pressure_before = solver.phase_times().seconds(Phase::pressure_solve);
    const std::uint64_t pressure_iterations_before = solver.pressure_solve_statistics().iterations;
    double dt_sum = 0;
    std::int64_t steps = 0;
    for (auto _ : state) {
        dt_sum += solver.dt();
        solver.step();
        ++steps;
    }
    const double solve = solver.phase_times().seconds(Phase::viscous_solve) - solve_before;
    const double total = solver.phase_times().total() - total_before;
    state.counters["particles"] = static_cast<double>(solver.fluid().size());
    state.counters["dt_s"] = dt_sum / static_cast<double>(steps);
    state.counters["simulated_s_per_wall_s"] =
        benchmark::Counter(dt_sum, benchmark::Counter::kIsRate);
    state.counters["cg_iterations_per_step"] =
        static_cast<double>(solver.viscous_solve_statistics().iterations - iterations_before) /
        static_cast<double>(steps);
    state.counters["viscous_solve_share"] = total > 0 ? solve / total : 0.0;
    if (s.pressure_solver == PressureSolver::implicit) {
        const double pressure =
            solver.phase_times().seconds(Phase::pressure_solve) - pressure_before;
        state.counters["pressure_iterations_per_step"] =
            static_cast<double>(solver.pressure_solve_statistics().iterations -
                                pressure_iterations_before) /
            static_cast<double>(steps);
        state.counters["pressure_solve_share"] = total > 0 ? pressure / total : 0.0;
    }
}

void BM_ExplicitStep(benchmark::State& state) {
    run_steps(state, ecc_settings(state.range(0), state.range(1) == 1, false));
}
BENCHMARK(BM_ExplicitStep)
    ->ArgNames({"particles", "form"})
    ->Args({20000, 0})
    ->Args({20000, 1})
    ->Args({50000, 0})
    ->Args({50000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void BM_ImplicitStep(benchmark::State& state) {
    run_steps(state, ecc_settings(state.range(0), true, true));
}
BENCHMARK(BM_ImplicitStep)
    ->ArgName("particles")
    ->Arg(20000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The implicit pressure step, dt forced to range(1) us.
void run_pressure_steps(benchmark::State& state, PressureGradient gradient) {
    SolverSettings s = ecc_settings(state.range(0), true, true);
    s.pressure_solver = PressureSolver::implicit;
    s.pressure_gradient = gradient;
    s.incremental_pressure = true;
    s.acceleration_cfl = 1; // dt_max sets the step
    s.dt_max = 1e-6 * static_cast<double>(state.range(1));
    run_steps(state, s);
}

void BM_ImplicitPressureStep(benchmark::State& state) {
    run_pressure_steps(state, PressureGradient::symmetric);
}
BENCHMARK(BM_ImplicitPressureStep)
    ->ArgNames({"particles", "dt_us"})
    ->Args({50000, 740})
    ->Args({50000, 2470})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The same with pressure_gradient = corrected (solver/incompressible_pressure.hpp).
void BM_CorrectedPressureStep(benchmark::State& state) {
    run_pressure_steps(state, PressureGradient::corrected);
}
BENCHMARK(BM_CorrectedPressureStep)
    ->ArgNames({"particles", "dt_us"})
    ->Args({50000, 740})
    ->Args({50000, 2470})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

} // namespace

BENCHMARK_MAIN();
