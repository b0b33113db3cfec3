// vfunnel (cases.md, "V-funnel"): the mortar V-funnel (top 270 x 30 mm, tapering over
// 240 mm to a 30 x 30 mm outlet, a 30 mm outlet section closed by a lid), filled to the top;
// the lid is removed at t = 0 and the fill drains into a container box (assumed
// 300 x 150 x 150 mm, its rim 50 mm below the outlet). Geometry: scene/v_funnel.hpp.
//
// Monitors: discharged_fraction (of the fill's mass below the outlet plane),
// outlet_speed_m_s (the mean downward speed in the outlet section). Indices:
// discharged_fraction (at the end), t_discharge_s (the first time the material left above
// the outlet plane is below 0.5 % of the fill), t_discharge_100_s (the first time none is
// left), R = 10 / t_discharge_s, max_outlet_speed_m_s (the largest outlet_speed_m_s over
// the run, every step), flow_stopped, flow_stop_s.
#include <fmt/format.h>

#include "cases/case_scenes.hpp"
#include "cases/workability_common.hpp"
#include "measure/discharge.hpp"
#include "measure/first_time.hpp"
#include "measure/running_maximum.hpp"
#include "scene/v_funnel.hpp"

namespace ecc {
namespace {

ParameterSchema vfunnel_parameters() {
    SolverDefaults solver = with_large_time_step(default_solver_settings(3));
    solver.t_end = 12.5;
    solver.output_interval = 0.1;
    ParameterSchema s = workability_schema(solver, default_fibre_parameters(3));
    const VFunnel f;
    s.real("funnel_top_width", f.top_width, "m", "the funnel's top opening along x", 1e-3, 10.0)
        .real("funnel_outlet_width", f.outlet_width, "m", "the outlet's width along x", 1e-3, 10.0)
        .real("funnel_depth", f.depth, "m", "the funnel's depth along y (constant)", 1e-3, 10.0)
        .real("funnel_taper_height", f.taper_height, "m", "height of the tapering part", 1e-3, 10.0)
        .real("funnel_outlet_height", f.outlet_height, "m", "height of the straight outlet section",
              1e-3, 10.0)
        .real("container_length", f.container_length, "m", "the container box along x", 1e-3, 10.0)
        .real("container_width", f.container_width, "m", "the container box along y", 1e-3, 10.0)
        .real("container_height", f.container_height, "m", "the container box's height", 1e-3, 10.0)
        .real("container_rim_gap", f.rim_gap, "m", "from the container's rim up to the lid", 0.0,
              10.0);
    add_release_parameters(s, "lid", "moved down");
    return s;
}

VFunnel read_funnel(const Config& c) {
    VFunnel f;
    f.top_width = c.real("funnel_top_width");
    f.outlet_width = c.real("funnel_outlet_width");
    f.depth = c.real("funnel_depth");
    f.taper_height = c.real("funnel_taper_height");
    f.outlet_height = c.real("funnel_outlet_height");
    f.container_length = c.real("container_length");
    f.container_width = c.real("container_width");
    f.container_height = c.real("container_height");
    f.rim_gap = c.real("container_rim_gap");
    f.lid = read_release(c, "lid");
    require(f.top_width > f.outlet_width,
            fmt::format("funnel_top_width: {} m must exceed funnel_outlet_width {} m", f.top_width,
                        f.outlet_width));
    require(f.container_length > f.top_width && f.container_width > f.depth,
            fmt::format("container_length, container_width: the container ({} x {} m) must be "
                        "larger than the funnel's top ({} x {} m)",
                        f.container_length, f.container_width, f.top_width, f.depth));
    return f;
}

FlowScene<3> vfunnel_scene(const Config& c, const SolverSettings& s) {
    return workability_scene<3>(v_funnel_geometry(read_funnel(c), s.dx), c, s);
}

void run(RunContext& context) {
    const Config& c = context.config;
    const SolverSettings s = read_solver_settings(c, 3);
    const VFunnel f = read_funnel(c);
    FlowScene<3> scene = vfunnel_scene(c, s);
    const Real plane = f.lid_z();
    const std::array<Real, 3> outlet_lo{-0.5 * f.outlet_width, -0.5 * f.depth, f.lid_z()};
    const std::array<Real, 3> outlet_hi{0.5 * f.outlet_width, 0.5 * f.depth, f.neck_z()};
    struct History {
        FirstTime below_half_percent{0.005, Reaching::below};
        FirstTime empty{1e-300, Reaching::below}; // nothing left above the plane
        RunningMaximum outlet_speed{0};
        void save(std::vector<Real>& state) const {
            below_half_percent.save(state);
            empty.save(state);
            outlet_speed.save(state);
        }
        void restore(MeasureStateReader& state) {
            below_half_percent.restore(state);
            empty.restore(state);
            outlet_speed.restore(state);
        }
    };
    auto history = std::make_shared<History>();
    FlowMeasurements<3> m;
    m.columns = {"discharged_fraction", "outlet_speed_m_s"};
    m.sample = [=](const FlowSolver<3>& solver) {
        return std::vector<Real>{1 - fraction_above<3>(solver.fluid(), plane),
                                 mean_downward_speed(solver.fluid(), outlet_lo, outlet_hi)};
    };
    add_step_observer<3>(
        m,
        [=](const FlowSolver<3>& solver) {
            const Real above = fraction_above<3>(solver.fluid(), plane);
            history->below_half_percent.observe(solver.time(), above);
            history->empty.observe(solver.time(), above);
            history->outlet_speed.observe(
                mean_downward_speed(solver.fluid(), outlet_lo, outlet_hi));
        },
        [history](std::vector<Real>& state) { history->save(state); },
        [history](MeasureStateReader& state) { history->restore(state); });
    const auto stop = watch_flow_stop<3>(m, c, scene);
    m.finish = [=](const FlowSolver<3>& solver, RunSummary& summary) {
        summary.indices["discharged_fraction"] = 1 - fraction_above<3>(solver.fluid(), plane);
        const auto still_held = [&](const char* what) {
            return fmt::format("the funnel still held {} by the end of the run, t = {:.4g} s", what,
                               solver.time());
        };
        if (history->below_half_percent.reached()) {
            summary.indices["t_discharge_s"] = history->below_half_percent.time();
            summary.indices["R"] = 10 / history->below_half_percent.time();
        } else {
            summary.not_measured("t_discharge_s", still_held("more than 0.5 % of its fill"));
            summary.not_measured("R", still_held("more than 0.5 % of its fill"));
        }
        if (history->empty.reached()) {
            summary.indices["t_discharge_100_s"] = history->empty.time();
        } else {
            summary.not_measured("t_discharge_100_s", still_held("mortar"));
        }
        summary.indices["max_outlet_speed_m_s"] = history->outlet_speed.value();
        record_flow_stop(*stop, summary);
    };
    run_flow<3>(context, std::move(scene), s, m);
}

const RegisterSceneCase registered{
    {
        .name = "vfunnel",
        .description = "Mortar V-funnel: discharge time t, R = 10/t, max outlet speed",
        .parameters = vfunnel_parameters,
        .run = run,
        .indices = {"discharged_fraction", "t_discharge_s", "R", "t_discharge_100_s",
                    "max_outlet_speed_m_s"},
    },
    [](const Config& c) -> AnyFlowScene { return vfunnel_scene(c, read_solver_settings(c, 3)); }};

} // namespace
} // namespace ecc
