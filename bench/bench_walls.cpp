// What the dummy-particle walls (walls.md section 1) cost beside model.md's repulsive wall,
// side by side in one run:
//   WallForceEvaluation/wall: one evaluation of DualSPHysics's 3D dam break (128k water
//     particles at dp = 8.5 mm, h = 1.732 dp; cases/dambreak_3d_scene.hpp), 2 threads,
//     wall 0 repulsive, 1 dummy (with the dummies' extrapolation; density diffusion off in
//     both, so only the wall differs), 2 dummy with the interface law (walls.md section 2,
//     tau_0i = 20 Pa, eta_i = 1000 Pa s/m: the slip fit in the extrapolation);
//   WallUBoxStep/wall: one predictor-corrector step of the U-box (scene/u_box.hpp at its
//     default dx = 4 mm, the mortar fill without fibres, the Cross model, the implicit
//     viscous step, pair form), 2 threads, after 5 warm-up steps from rest.
// Counters: particles, boundary_particles (the wall's particle count), and for the step dt_s
// and cg_iterations_per_step.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "cases/dambreak_3d_scene.hpp"
#include "scene/scene_assembly.hpp"
#include "scene/u_box.hpp"
#include "solver/flow_solver.hpp"

namespace {

using namespace ecc;

WallModel wall_model(const benchmark::State& state) {
    return state.range(0) >= 1 ? WallModel::dummy : WallModel::repulsive;
}

void counters(benchmark::State& state, const FlowSolver<3>& solver) {
    state.counters["particles"] = static_cast<double>(solver.fluid().size());
    state.counters["boundary_particles"] = static_cast<double>(solver.scene().walls.size());
}

void BM_WallForceEvaluation(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    ParameterSchema schema;
    add_solver_parameters(schema, dambreak_3d_defaults());
    SolverSettings s = read_solver_settings(Config("dambreak-3d", schema), 3);
    s.wall_model = wall_model(state);
    s.wall_slip = state.range(0) == 2 ? WallSlip::interface : WallSlip::none;
    s.wall_yield_stress = 20;
    s.wall_slip_coefficient = 1000;
    FlowSolver<3> solver(dambreak_3d_scene(s), s);
    for (auto _ : state) {
        solver.evaluate();
        benchmark::ClobberMemory();
    }
    counters(state, solver);
}
BENCHMARK(BM_WallForceEvaluation)
    ->ArgName("wall")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void BM_WallUBoxStep(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    ParameterSchema schema;
    add_solver_parameters(schema, default_solver_settings(3));
    SolverSettings s = read_solver_settings(Config("ubox", schema), 3);
    s.wall_model = wall_model(state);
    s.viscous_form = ViscousForm::pair;
    s.implicit_viscosity = true;
    FlowSolver<3> solver(assemble_flow_scene<3>(u_box_geometry(UBox{}, s.dx), s, {}, 1), s);
    for (int k = 0; k < 5; ++k) {
        solver.step();
    }
    const std::uint64_t iterations_before = solver.viscous_solve_statistics().iterations;
    double dt_sum = 0;
    std::int64_t steps = 0;
    for (auto _ : state) {
        dt_sum += solver.dt();
        solver.step();
        ++steps;
    }
    counters(state, solver);
    state.counters["dt_s"] = dt_sum / static_cast<double>(steps);
    state.counters["cg_iterations_per_step"] =
        static_cast<double>(solver.viscous_solve_statistics().iterations - iterations_before) /
        static_cast<double>(steps);
}
BENCHMARK(BM_WallUBoxStep)
    ->ArgName("wall")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

} // namespace

BENCHMARK_MAIN();
