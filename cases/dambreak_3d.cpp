// dambreak-3d: DualSPHysics's dam break against an obstacle (cases/dambreak_3d_scene.hpp),
// about 171k particles at the default dp = 8.5 mm. The solver's 3D reference case and its
// performance benchmark (bench/bench_solver.cpp). Index: the front's farthest x along the
// tank at the end, front_x_m.
#include <algorithm>

#include "app/case_registry.hpp"
#include "cases/dambreak_3d_scene.hpp"
#include "run/flow_run.hpp"

namespace ecc {
namespace {

ParameterSchema dambreak_3d_parameters() {
    ParameterSchema s;
    add_solver_parameters(s, dambreak_3d_defaults());
    return s;
}

void run(RunContext& context) {
    const SolverSettings s = read_solver_settings(context.config, 3);
    FlowMeasurements<3> m;
    auto front = [](const FlowSolver<3>& solver) {
        const auto& x = solver.fluid().x[0];
        return *std::max_element(x.begin(), x.end());
    };
    m.columns = {"front_x_m"};
    m.sample = [=](const FlowSolver<3>& solver) { return std::vector<Real>{front(solver)}; };
    m.finish = [=](const FlowSolver<3>& solver, RunSummary& summary) {
        summary.indices["front_x_m"] = front(solver);
    };
    run_flow<3>(context, dambreak_3d_scene(s), s, m);
}

const RegisterCase dambreak_3d{{
    .name = "dambreak-3d",
    .description = "Verification: DualSPHysics's dam break against an obstacle, 3D",
    .parameters = dambreak_3d_parameters,
    .run = run,
}};

} // namespace
} // namespace ecc
