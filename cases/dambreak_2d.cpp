// dambreak-2d: the collapse of a water column (verification, model.md sections 3, 4, 6),
// as Koshizuka & Oka (1996): a column of width a = 0.146 m and height 2a against the left
// wall of a tank 4a long, released at t = 0. The surge front x_f along the floor, as
// Z = x_f/a against T = t sqrt(2 g/a), is compared with the experiments of Koshizuka &
// Oka (1996) and of Martin & Moyce (1952, n^2 = 2, a = 2.25 in).
//
// Indices: front_error_max_koshizuka_oka and front_error_max_martin_moyce (the largest
// relative difference |Z - Z_exp| / Z_exp over the experimental points with T <= 2.5),
// and front_Z_at_T2 (Z at T = 2). A run that ends before T = 2.5 (or 2) leaves them null,
// with the reason in the summary's notes.
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "app/case_registry.hpp"
#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_sampling.hpp"
#include "measure/time_history.hpp"
#include "run/flow_run.hpp"
#include "scene/lattice_fill.hpp"

namespace ecc {
namespace {

struct SurgePoint {
    Real time;  // T = t sqrt(2 g / a)
    Real front; // Z = x_f / a
};

// The front errors are over the experimental points with T <= error_window.
constexpr Real error_window = 2.5;

// Koshizuka & Oka (1996), Nucl. Sci. Eng. 123, 421-434, their experiment (Fig. 5).
const std::vector<SurgePoint> koshizuka_oka = {{0.381, 1.111}, {0.769, 1.252}, {1.153, 1.505},
                                               {1.537, 1.892}, {1.935, 2.241}, {2.323, 2.615},
                                               {2.719, 3.003}, {3.096, 3.624}};
// Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, 312-324, Fig. 3, n^2 = 2, a = 2.25 in.
const std::vector<SurgePoint> martin_moyce = {
    {0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}};

ParameterSchema dambreak_parameters() {
    SolverDefaults d = default_solver_settings(2);
    d.dx = 0.146 / 40;
    d.t_end = 0.3; // T = 3.5
    d.output_interval = 0.02;
    d.rheology = "newtonian";
    d.rho0 = 1000;
    d.mu_b = 1e-3;           // water
    d.wall_viscosity = 1e-6; // water's kinematic viscosity, m^2/s
    d.artificial_viscosity = 0.1;
    d.coef_c = 20;
    ParameterSchema s;
    add_solver_parameters(s, d);
    s.real("column_width", 0.146, "m", "a: width of the water column (height 2a, tank 4a)", 1e-3,
           100.0);
    return s;
}

FlowScene<2> dambreak_scene(const Config& c, const SolverSettings& s) {
    const Real a = c.real("column_width"), dx = s.dx;
    FlowScene<2> scene;
    const Real height = 2 * a;
    scene.fill_bottom = 0;
    scene.fill_height = height;
    const auto eos =
        TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity, height);
    // The column fills the lattice cells of [0, a] x [0, 2a]: its first particles sit half a
    // spacing from the walls, and its front starts at x_f = a (Z = 1).
    add_lattice_fill<2>(scene.fluid, {0, 0}, {a, height}, dx, height, eos, s.gravity);
    scene.walls.add(
        s.wall_model == WallModel::dummy
            ? dummy_open_box(2, {0, 0, 0}, {4 * a, 3 * a, 0}, dx, dummy_layer_count(s.h, dx))
            : sample_open_box_2d({0, 0, 0}, {4 * a, 3 * a, 0}, dx),
        0);
    scene.parts.push_back({"tank", MotionSchedule::stationary()});
    const Real margin = 4 * s.h;
    scene.lower = {-margin, -margin};
    scene.upper = {4 * a + margin, 6 * a};
    scene.body_force = {0, -s.gravity};
    return scene;
}

// The front: the rightmost fluid particle plus half a spacing (a particle's extent).
Real front_of(const FlowSolver<2>& solver) {
    const auto& x = solver.fluid().x[0];
    return *std::max_element(x.begin(), x.end()) + 0.5 * solver.settings().dx;
}

// The largest relative difference |Z - Z_exp| / Z_exp over the experimental points with
// T <= up_to that the history covers.
Real worst_error(const TimeHistory& front, const std::vector<SurgePoint>& experiment, Real up_to) {
    Real worst = 0;
    for (const auto& e : experiment) {
        if (e.time <= up_to && e.time <= front.last_time()) {
            worst = std::max(worst, std::abs(front.at(e.time) - e.front) / e.front);
        }
    }
    return worst;
}

void run(RunContext& context) {
    const SolverSettings s = read_solver_settings(context.config, 2);
    const Real a = context.config.real("column_width");
    const Real time_scale = std::sqrt(2 * s.gravity / a);
    auto history = std::make_shared<TimeHistory>(); // Z(T) after every step
    history->record(0, 1);                          // the front starts at the column's face, Z = 1
    FlowMeasurements<2> m;
    m.columns = {"T", "front_Z"};
    m.sample = [=](const FlowSolver<2>& solver) {
        return std::vector<Real>{solver.time() * time_scale, front_of(solver) / a};
    };
    add_step_observer<2>(
        m,
        [=](const FlowSolver<2>& solver) {
            history->record(solver.time() * time_scale, front_of(solver) / a);
        },
        [history](std::vector<Real>& state) { history->save(state); },
        [history](MeasureStateReader& state) { history->restore(state); });
    m.finish = [=](const FlowSolver<2>&, RunSummary& summary) {
        // Each index needs the history up to its time: a shorter run measured none of it.
        const Real reached = history->last_time();
        const auto ended_before = [&](Real T) {
            return fmt::format("the run ended at T = {:.3g}, before T = {} (raise t_end to {:.3g} "
                               "s)",
                               reached, T, T / time_scale);
        };
        for (const auto& [name, experiment] :
             {std::pair{"front_error_max_koshizuka_oka", &koshizuka_oka},
              std::pair{"front_error_max_martin_moyce", &martin_moyce}}) {
            if (reached >= error_window) {
                summary.indices[name] = worst_error(*history, *experiment, error_window);
            } else {
                summary.not_measured(name, ended_before(error_window));
            }
        }
        if (reached >= 2.0) {
            summary.indices["front_Z_at_T2"] = history->at(2.0);
        } else {
            summary.not_measured("front_Z_at_T2", ended_before(2.0));
        }
    };
    run_flow<2>(context, dambreak_scene(context.config, s), s, m);
}

const RegisterCase dambreak_2d{{
    .name = "dambreak-2d",
    .description = "Verification: collapse of a water column (Koshizuka & Oka 1996), 2D",
    .parameters = dambreak_parameters,
    .run = run,
}};

} // namespace
} // namespace ecc
