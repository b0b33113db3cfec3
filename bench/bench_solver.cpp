// Whole-evaluation figures of the WCSPH solver on DualSPHysics's 3D dam break
// (cases/dambreak_3d_scene.hpp; 171k particles at dp = 8.5 mm, h = 1.732 dp):
//   ForceEvaluation: one evaluation (pass 1: kernel sums, velocity gradient, continuity;
//     pass 2: momentum with pressure, artificial viscosity, viscous stress; walls),
//     Newtonian water, at the start of the run, on 1 and 2 threads;
//   CrossStep: one full predictor-corrector step (two evaluations, integration, time
//     step) with the Cross model;
//   ParticleStep: time per particle-step at about 2e4, 2e5 and 2e6 particles (dp scaled).
// Counters: particles, pairs within 2h, pair-evaluations/s (two passes count two),
// bytes per particle of the fluid's arrays, of its neighbour list and of its list of
// boundary neighbours.
#include <cmath>
#include <memory>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "cases/dambreak_3d_scene.hpp"
#include "solver/flow_solver.hpp"

namespace {

using namespace ecc;

SolverSettings settings(Real dp, RheologyModel rheology) {
    ParameterSchema schema;
    add_solver_parameters(schema, dambreak_3d_defaults());
    Config config("dambreak-3d", schema);
    config.apply_assignment("dx=" + std::to_string(dp));
    SolverSettings s = read_solver_settings(config, 3);
    s.rheology = rheology;
    if (rheology == RheologyModel::cross) { // fresh ECC
        s.material = RheologyParameters{};
    }
    return s;
}

std::size_t pairs_within_support(const FlowSolver<3>& solver) {
    const Particles& p = solver.fluid();
    const auto& grid = solver.fluid_grid();
    const Real support2 = grid.support() * grid.support();
    std::size_t pairs = 0;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
        const IndexRange own = grid.particle_range(c);
        for (ParticleIndex a = own.begin; a != own.end; ++a) {
            grid.for_each_neighbour_range(c, [&](ParticleIndex b0, ParticleIndex e, const auto&) {
                for (ParticleIndex b = b0; b != e; ++b) {
                    Real r2 = 0;
                    for (int d = 0; d < 3; ++d) {
                        const Real dx = p.x[d][a] - p.x[d][b];
                        r2 += dx * dx;
                    }
                    pairs += r2 <= support2;
                }
            });
        }
    }
    return pairs;
}

std::size_t bytes_per_particle(const FlowSolver<3>& solver) {
    Particles& p = const_cast<Particles&>(solver.fluid());
    std::size_t bytes = 0;
    p.for_each_field([&](auto& field) { bytes += field.size() * sizeof(field[0]); });
    return bytes / p.size();
}

void report(benchmark::State& state, const FlowSolver<3>& solver, double evaluations) {
    const double n = static_cast<double>(solver.fluid().size());
    const double pairs = static_cast<double>(pairs_within_support(solver));
    state.counters["particles"] = n;
    state.counters["boundary_particles"] = static_cast<double>(solver.scene().walls.size());
    state.counters["pairs_within_2h"] = pairs;
    state.counters["pair_evaluations_per_s"] =
        benchmark::Counter(2 * evaluations * pairs, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["particle_evaluations_per_s"] =
        benchmark::Counter(evaluations * n, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["bytes_per_particle"] = static_cast<double>(bytes_per_particle(solver));
    state.counters["neighbour_list_bytes_per_particle"] =
        static_cast<double>(solver.fluid_neighbours().entry_count() * sizeof(ParticleIndex)) / n;
    state.counters["wall_list_bytes_per_particle"] =
        static_cast<double>(solver.wall_neighbours().entry_count() * sizeof(ParticleIndex)) / n;
}

void BM_ForceEvaluation(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(state.range(0)));
    const SolverSettings s = settings(0.0085, RheologyModel::newtonian);
    FlowSolver<3> solver(dambreak_3d_scene(s), s);
    for (auto _ : state) {
        solver.evaluate();
        benchmark::ClobberMemory();
    }
    report(state, solver, 1);
}
BENCHMARK(BM_ForceEvaluation)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void BM_CrossStep(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    const SolverSettings s = settings(0.0085, RheologyModel::cross);
    FlowSolver<3> solver(dambreak_3d_scene(s), s);
    for (auto _ : state) {
        solver.step();
    }
    report(state, solver, 2);
}
BENCHMARK(BM_CrossStep)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_ParticleStep(benchmark::State& state) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    const Real dp = 0.0085 * std::cbrt(171000.0 / static_cast<double>(state.range(0)));
    const SolverSettings s = settings(dp, RheologyModel::newtonian);
    FlowSolver<3> solver(dambreak_3d_scene(s), s);
    for (auto _ : state) {
        solver.step();
    }
    const double n = static_cast<double>(solver.fluid().size());
    state.counters["particles"] = n;
    state.counters["seconds_per_particle_step"] = benchmark::Counter(
        n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParticleStep)
    ->ArgName("particles")
    ->Arg(20000)
    ->Arg(200000)
    ->Arg(2000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

} // namespace

BENCHMARK_MAIN();
