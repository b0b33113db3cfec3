// hydrostatic-2d / hydrostatic-3d: a column of water at rest in an open tank (verification,
// model.md sections 3, 4 and 6). It must settle to the hydrostatic pressure
// P = rho0 g (H - z), stay inside the walls, and come to rest.
//
// Indices: pressure_error_max (the largest relative error of the layer-mean pressure
// against rho0 g (H - z), over the layers more than three spacings below the surface H,
// which is measured: the mean height of each column's top particle plus dx/2),
// max_speed_m_s (at the end) and max_speed_over_sqrt_gH.
#include <algorithm>
#include <cmath>

#include "app/case_registry.hpp"
#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_sampling.hpp"
#include "measure/hydrostatic_pressure.hpp"
#include "run/flow_run.hpp"
#include "scene/lattice_fill.hpp"
#include "scene/scene_geometry.hpp"

namespace ecc {
namespace {

template <int D>
ParameterSchema hydrostatic_parameters() {
    SolverDefaults d = default_solver_settings(D);
    d.dx = D == 2 ? 0.004 : 0.01;
    d.t_end = 2.0;
    d.output_interval = 0.1;
    d.rheology = "newtonian";
    d.rho0 = 1000;
    // A viscous liquid settles in a fraction of the time water needs; the hydrostatic
    // answer does not depend on the viscosity.
    d.mu_b = 2.0;
    // Wall friction as the liquid's own kinematic viscosity (the ECC default 0.55 m^2/s is
    // calibrated for fresh mortar and is unstable at a water column's acoustic time step).
    d.wall_viscosity = d.mu_b / d.rho0;
    d.artificial_viscosity = 0.1;
    ParameterSchema s;
    add_solver_parameters(s, d);
    s.real("tank_width", D == 2 ? 0.2 : 0.1, "m", "inner width of the tank (x, and y in 3D)", 1e-3,
           100.0)
        .real("fill_height", D == 2 ? 0.2 : 0.1, "m", "height of the water column", 1e-3, 100.0)
        .real("tank_height", D == 2 ? 0.3 : 0.15, "m", "height of the tank walls", 1e-3, 100.0);
    return s;
}

template <int D>
FlowScene<D> hydrostatic_scene(const Config& c, const SolverSettings& s) {
    const Real width = c.real("tank_width"), fill = c.real("fill_height");
    const Real tank = std::max(c.real("tank_height"), fill);
    const Real dx = s.dx;
    FlowScene<D> scene;
    scene.fill_bottom = 0;
    const bool dummy = s.wall_model == WallModel::dummy;
    // Repulsive walls: the lattice starts one spacing from each wall; the top particle is at
    // `fill`, the free surface half a spacing above it. Dummy walls: the lattice fills the
    // tank's cells from its walls (walls.md section 1: fluid and wall tile space), to the
    // whole number of rows nearest `fill`, the surface on the top row's upper face.
    const Real surface =
        dummy ? lattice_height(fill, dx) : std::floor(fill / dx + 1e-9) * dx + 0.5 * dx;
    scene.fill_height = surface;
    const auto eos =
        TaitEquationOfState::from_fill_height(s.material.density, s.coef_c, s.gravity, surface);
    std::array<Real, D> lower, upper;
    lower.fill(dummy ? 0 : 0.5 * dx);
    upper.fill(dummy ? width : width - 0.5 * dx);
    upper[D - 1] = surface;
    add_lattice_fill<D>(scene.fluid, lower, upper, dx, surface, eos, s.gravity);

    Vec3 box_lower{0, 0, 0}, box_upper{width, width, width};
    box_upper[D - 1] = tank;
    const auto samples =
        dummy    ? dummy_open_box(D, box_lower, box_upper, dx, dummy_layer_count(s.h, dx))
        : D == 2 ? sample_open_box_2d(box_lower, box_upper, dx)
                 : sample_open_box_3d(box_lower, box_upper, dx);
    scene.walls.add(samples, 0);
    scene.parts.push_back({"tank", MotionSchedule::stationary()});

    const Real margin = 4 * s.h;
    scene.lower.fill(-margin);
    scene.upper.fill(width + margin);
    scene.upper[D - 1] = tank + margin;
    scene.body_force.fill(0);
    scene.body_force[D - 1] = -s.gravity;
    return scene;
}

// The largest layer-mean pressure error below the top three layers.
template <int D>
Real pressure_error(const FlowSolver<D>& solver) {
    const SolverSettings& s = solver.settings();
    Real worst = 0;
    for (const PressureLayer& layer :
         hydrostatic_layers<D>(solver.fluid(), s.dx, s.material.density * s.gravity)) {
        worst = std::max(worst, layer.relative_error());
    }
    return worst;
}

template <int D>
void run(RunContext& context) {
    const SolverSettings s = read_solver_settings(context.config, D);
    FlowMeasurements<D> m;
    m.columns = {"pressure_error_max"};
    m.sample = [](const FlowSolver<D>& solver) {
        return std::vector<Real>{pressure_error(solver)};
    };
    m.finish = [](const FlowSolver<D>& solver, RunSummary& summary) {
        Real max_speed2 = 0;
        const Particles& p = solver.fluid();
        for (std::size_t a = 0; a < p.size(); ++a) {
            Real v2 = 0;
            for (int d = 0; d < D; ++d) {
                v2 += p.v[d][a] * p.v[d][a];
            }
            max_speed2 = std::max(max_speed2, v2);
        }
        const Real height = solver.scene().fill_height;
        summary.indices["pressure_error_max"] = pressure_error(solver);
        summary.indices["max_speed_m_s"] = std::sqrt(max_speed2);
        summary.indices["max_speed_over_sqrt_gH"] =
            std::sqrt(max_speed2) / std::sqrt(solver.settings().gravity * height);
    };
    run_flow<D>(context, hydrostatic_scene<D>(context.config, s), s, m);
}

const RegisterCase hydrostatic_2d{{
    .name = "hydrostatic-2d",
    .description = "Verification: a water column settling at rest in a tank, 2D",
    .parameters = hydrostatic_parameters<2>,
    .run = run<2>,
}};

const RegisterCase hydrostatic_3d{{
    .name = "hydrostatic-3d",
    .description = "Verification: a water column settling at rest in a tank, 3D",
    .parameters = hydrostatic_parameters<3>,
    .run = run<3>,
}};

} // namespace
} // namespace ecc
