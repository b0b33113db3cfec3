// The fixed workload of the instruction-count regression check (tests/perf/): a fixed
// number of predictor-corrector steps of the dambreak-3d geometry
// (cases/dambreak_3d_scene.hpp, Newtonian water, the case's own settings) at a coarse
// spacing, on one thread. tests/perf/check_instructions.py runs it under callgrind and
// counts only the instructions executed inside measured_steps(); this program prints
// what it ran, as one JSON object on stdout, so the count can be divided into
// instructions per particle-step (fluid particles times steps).
//
//   instructions_per_step [--dx METRES] [--steps N]
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "cases/dambreak_3d_scene.hpp"
#include "solver/flow_solver.hpp"

namespace {

using namespace ecc;

struct Workload {
    Real dx = 0.04;
    int steps = 10;
};

Workload parse(int argc, char** argv) {
    Workload w;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string_view key = argv[i];
        if (key == "--dx") {
            w.dx = std::stod(argv[i + 1]);
        } else if (key == "--steps") {
            w.steps = std::stoi(argv[i + 1]);
        } else {
            throw std::invalid_argument("unknown option " + std::string(key));
        }
    }
    if (argc % 2 == 0) {
        throw std::invalid_argument("every option takes one value");
    }
    return w;
}

// The counted region: callgrind's --toggle-collect names this function.
[[gnu::noinline]] void measured_steps(FlowSolver<3>& solver, int steps) {
    for (int i = 0; i < steps; ++i) {
        solver.step();
    }
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Workload w = parse(argc, argv);
        tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
        ParameterSchema schema;
        add_solver_parameters(schema, dambreak_3d_defaults());
        Config config("dambreak-3d", schema);
        config.apply_assignment("dx=" + std::to_string(w.dx));
        const SolverSettings settings = read_solver_settings(config, 3);
        FlowSolver<3> solver(dambreak_3d_scene(settings), settings);
        measured_steps(solver, w.steps);
        const nlohmann::json ran = {
            {"case", "dambreak-3d"},
            {"dx", settings.dx},
            {"threads", 1},
            {"steps", solver.steps()},
            {"fluid_particles", solver.fluid().size()},
            {"boundary_particles", solver.scene().walls.size()},
            {"neighbour_rebuilds", solver.neighbour_rebuilds()},
            {"simulated_time_s", solver.time()},
        };
        std::cout << ran.dump() << '\n';
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "instructions_per_step: " << e.what() << '\n';
        return 2;
    }
}
