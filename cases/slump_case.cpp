// The slump-flow test (cases.md): a cone frustum on a plate, filled and lifted at 0.1 m/s
// from t = 0; the material spreads on the plate until the flow stops (or t_end = 15.5 s).
//
// Monitors: spread_m (d), Gamma. Indices: spread_m (final d), Gamma
// ((d^2 - d0^2)/d0^2, d0 the cone's bottom diameter), t500_s (the first time d >= 0.5 m,
// when it gets there), flow_stopped and flow_stop_s (measure/flow_stop.hpp).
#include "cases/slump_case.hpp"

#include <numbers>

#include <fmt/format.h>

#include "cases/workability_common.hpp"
#include "measure/bingham_heap.hpp"
#include "measure/first_time.hpp"
#include "measure/spread.hpp"

namespace ecc {

namespace {

SlumpCone read_cone(const Config& c) {
    SlumpCone cone;
    cone.top_diameter = c.real("cone_top_diameter");
    cone.bottom_diameter = c.real("cone_bottom_diameter");
    cone.height = c.real("cone_height");
    cone.plate_width = c.real("plate_width");
    cone.lift_speed = c.real("cone_lift_speed");
    cone.lift_clearance = c.real("cone_lift_clearance");
    require(cone.plate_width > cone.bottom_diameter,
            fmt::format("plate_width: {} m must exceed cone_bottom_diameter {} m", cone.plate_width,
                        cone.bottom_diameter));
    return cone;
}

template <int D>
FlowScene<D> slump_scene(const Config& c, const SolverSettings& s) {
    return workability_scene<D>(slump_cone_geometry<D>(read_cone(c), s.dx), c, s);
}

template <int D>
void run_slump(RunContext& context) {
    const Config& c = context.config;
    const SolverSettings s = read_solver_settings(c, D);
    FlowScene<D> scene = slump_scene<D>(c, s);
    const Real d0 = c.real("cone_bottom_diameter"), dx = s.dx, support = 2 * s.h;
    auto t500 = std::make_shared<FirstTime>(0.5, Reaching::at_least);
    FlowMeasurements<D> m;
    m.columns = {"spread_m", "Gamma"};
    m.sample = [=](const FlowSolver<D>& solver) {
        const Real d = spread_diameter<D>(solver.fluid(), 0, support, dx);
        return std::vector<Real>{d, deformability_index(d, d0)};
    };
    add_step_observer<D>(
        m,
        [=](const FlowSolver<D>& solver) {
            t500->observe(solver.time(), spread_diameter<D>(solver.fluid(), 0, support, dx));
        },
        [t500](std::vector<Real>& state) { t500->save(state); },
        [t500](MeasureStateReader& state) { t500->restore(state); });
    const auto stop = watch_flow_stop<D>(m, c, scene);
    m.finish = [=](const FlowSolver<D>& solver, RunSummary& summary) {
        const Real d = spread_diameter<D>(solver.fluid(), 0, support, dx);
        summary.indices["spread_m"] = d;
        summary.indices["Gamma"] = deformability_index(d, d0);
        if (t500->reached()) {
            summary.indices["t500_s"] = t500->time();
        } else {
            summary.not_measured("t500_s", fmt::format("the spread had not reached 500 mm by the "
                                                       "end of the run, t = {:.4g} s",
                                                       solver.time()));
        }
        record_flow_stop(*stop, summary);
    };
    run_flow<D>(context, std::move(scene), s, m);
}

// tau_B from a measured spread: the Bingham heap of the cone's fill (2D: its trapezoid's
// area; 3D: the frustum's volume).
std::optional<double> heap_first_guess(int dimension, const Config& c, const std::string& index,
                                       const std::string& key, double measured) {
    if (key != "tau_B" || index != "spread_m") {
        return std::nullopt;
    }
    const double top = c.real("cone_top_diameter"), bottom = c.real("cone_bottom_diameter");
    const double height = c.real("cone_height"), rho = c.real("rho0"), g = c.real("gravity");
    if (dimension == 2) {
        return heap_yield_stress_2d((top + bottom) / 2 * height, measured, rho, g);
    }
    const double r1 = top / 2, r2 = bottom / 2;
    const double volume = std::numbers::pi * height * (r1 * r1 + r1 * r2 + r2 * r2) / 3;
    return heap_yield_stress_3d(volume, measured, rho, g);
}

} // namespace

CaseDefinition slump_case(const SlumpCaseDefaults& d) {
    const int dimension = d.dimension;
    auto parameters = [d] {
        SolverDefaults solver = default_solver_settings(d.dimension);
        solver.dx = d.dx;
        solver.t_end = 15.5;
        solver.output_interval = d.output_interval;
        FibreDefaults fibres = default_fibre_parameters(d.dimension);
        fibres.count = d.fibre_count;
        ParameterSchema s = workability_schema(solver, fibres);
        s.real("cone_top_diameter", d.cone.top_diameter, "m", "the cone's top inner diameter", 1e-3,
               10.0)
            .real("cone_bottom_diameter", d.cone.bottom_diameter, "m",
                  "the cone's bottom inner diameter d0", 1e-3, 10.0)
            .real("cone_height", d.cone.height, "m", "the cone's height (the fill height)", 1e-3,
                  10.0)
            .real("plate_width", d.cone.plate_width, "m",
                  d.dimension == 2 ? "the plate's length, centred on the cone"
                                   : "the side of the square plate, centred on the cone",
                  1e-3, 100.0)
            .real("cone_lift_speed", d.cone.lift_speed, "m/s", "the cone is lifted at this speed",
                  1e-4, 100.0)
            .real("cone_lift_clearance", d.cone.lift_clearance, "m",
                  "the cone is removed once lifted this far", 1e-4, 100.0);
        return s;
    };
    return {
        .name = d.name,
        .description = d.description,
        .parameters = parameters,
        .run = dimension == 2 ? std::function<void(RunContext&)>(run_slump<2>) : run_slump<3>,
        .indices = {"spread_m", "Gamma", "t500_s", "flow_stop_s"},
        .first_guess =
            [dimension](const Config& c, const std::string& index, const std::string& key,
                        double measured) {
                return heap_first_guess(dimension, c, index, key, measured);
            },
    };
}

SceneBuilder slump_scene_builder(int dimension) {
    return [dimension](const Config& c) -> AnyFlowScene {
        if (dimension == 2) {
            return slump_scene<2>(c, read_solver_settings(c, 2));
        }
        return slump_scene<3>(c, read_solver_settings(c, 3));
    };
}

} // namespace ecc
