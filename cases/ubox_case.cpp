// The U-box test (cases.md): chamber 1 filled to H0 = 300 mm behind a gate, the gate
// lifted at t = 0 (instantly by default), the fill passing the bars into chamber 2 until
// the levels settle. Geometry: scene/u_box.hpp (assumed 100 x 140 mm chambers, 400 tall).
//
// Monitors: H_m (the mean free-surface height in chamber 2, measure/chamber_fill.hpp),
// H1_m (in chamber 1), fibres_passed. Indices: H_m and H1_m at the end, H0_m (H1_m at
// t = 0, measured the same way; the nominal fill_height less the lattice's rounding plus
// the fibre particles' volume), L = 2 H / H0,
// levelling_stop_s (the time the levelling stops: the one flow-stop time of
// measure/flow_stop.hpp, so that every case says "stopped" the same way), flow_stopped,
// flow_stop_s, fibres_passed (fibres whose centroid is in chamber 2), and with bars
// fibres_held_at_bars (fibres with a particle within one link rest length r0_f of a bar's
// surface).
#include "cases/ubox_case.hpp"

#include <fmt/format.h>

#include "cases/workability_common.hpp"
#include "measure/chamber_fill.hpp"
#include "scene/u_box.hpp"

namespace ecc {

namespace {

UBox read_ubox(const Config& c) {
    UBox u;
    u.chamber_length = c.real("chamber_length");
    u.width = c.real("chamber_width");
    u.height = c.real("chamber_height");
    u.partition = c.real("partition_thickness");
    u.opening_height = c.real("gate_opening_height");
    u.fill_height = c.real("fill_height");
    u.bar_count = static_cast<int>(c.integer("bar_count"));
    u.bar_diameter = c.real("bar_diameter");
    u.bar_spacing = c.real("bar_spacing");
    u.gate = read_release(c, "gate");
    require(u.fill_height < u.height && u.opening_height < u.height,
            fmt::format("fill_height, gate_opening_height: {} m and {} m must be below "
                        "chamber_height {} m",
                        u.fill_height, u.opening_height, u.height));
    if (u.bar_count > 0) {
        const Real span = (u.bar_count - 1) * u.bar_spacing + u.bar_diameter;
        require(u.bar_count == 1 || u.bar_spacing > u.bar_diameter,
                fmt::format("bar_spacing: {} m must exceed bar_diameter {} m", u.bar_spacing,
                            u.bar_diameter));
        require(span < u.width,
                fmt::format("bar_count, bar_spacing, bar_diameter: {} bars span {} m, more than "
                            "chamber_width {} m",
                            u.bar_count, span, u.width));
    }
    return u;
}

FlowScene<3> ubox_scene(const Config& c, const SolverSettings& s) {
    return workability_scene<3>(u_box_geometry(read_ubox(c), s.dx), c, s);
}

void run(RunContext& context) {
    const Config& c = context.config;
    const SolverSettings s = read_solver_settings(c, 3);
    const UBox u = read_ubox(c);
    FlowScene<3> scene = ubox_scene(c, s);
    const std::array<Real, 2> chamber2_lo{u.chamber2_lower_x(), 0};
    const std::array<Real, 2> chamber2_hi{u.chamber2_upper_x(), u.width};
    const std::array<Real, 2> chamber1_lo{0, 0}, chamber1_hi{u.chamber_length, u.width};
    // H0 measured as H is (the fill's volume over chamber 1's footprint, fibre particles
    // included: they carry a mortar particle's volume), so that L = 1 at full levelling.
    const Real h0 = mean_fill_height(scene.fluid, chamber1_lo, chamber1_hi);
    const Real reach = scene.fibres ? scene.fibres->rest_length() : 0;
    FlowMeasurements<3> m;
    m.columns = {"H_m", "H1_m", "fibres_passed"};
    m.sample = [=](const FlowSolver<3>& solver) {
        const Particles& p = solver.fluid();
        return std::vector<Real>{mean_fill_height(p, chamber2_lo, chamber2_hi),
                                 mean_fill_height(p, chamber1_lo, chamber1_hi),
                                 static_cast<Real>(fibres_beyond(p, u.chamber2_lower_x()))};
    };
    const auto stop = watch_flow_stop<3>(m, c, scene);
    m.finish = [=](const FlowSolver<3>& solver, RunSummary& summary) {
        const Particles& p = solver.fluid();
        const Real h = mean_fill_height(p, chamber2_lo, chamber2_hi);
        summary.indices["H_m"] = h;
        summary.indices["H1_m"] = mean_fill_height(p, chamber1_lo, chamber1_hi);
        summary.indices["H0_m"] = h0;
        summary.indices["L"] = 2 * h / h0;
        if (stop->stopped()) {
            summary.indices["levelling_stop_s"] = stop->stop_time();
        } else {
            summary.not_measured("levelling_stop_s", "the flow had not stopped by the end of "
                                                     "the run");
        }
        record_flow_stop(*stop, summary);
        summary.indices["fibres_passed"] =
            static_cast<double>(fibres_beyond(p, u.chamber2_lower_x()));
        if (u.bar_count > 0) {
            summary.indices["fibres_held_at_bars"] = static_cast<double>(
                fibres_at_bars(p, u.bar_centres(), 0.5 * u.bar_diameter, u.opening_height, reach));
        }
    };
    run_flow<3>(context, std::move(scene), s, m);
}

} // namespace

CaseDefinition ubox_case(const std::string& name, const std::string& description, int bars) {
    auto parameters = [bars] {
        SolverDefaults solver = with_large_time_step(default_solver_settings(3));
        solver.t_end = 12.5;
        solver.output_interval = 0.1;
        ParameterSchema s = workability_schema(solver, default_fibre_parameters(3));
        const UBox u;
        s.real("chamber_length", u.chamber_length, "m", "each chamber along x", 1e-3, 10.0)
            .real("chamber_width", u.width, "m", "the chambers along y", 1e-3, 10.0)
            .real("chamber_height", u.height, "m", "the chambers' height", 1e-3, 10.0)
            .real("partition_thickness", u.partition, "m", "the partition between them", 1e-3, 1.0)
            .real("gate_opening_height", u.opening_height, "m",
                  "the gate opening at the partition's bottom", 1e-3, 10.0)
            .real("fill_height", u.fill_height, "m", "H0: chamber 1's fill height", 1e-3, 10.0)
            .integer("bar_count", bars, "reinforcing bars in the opening (0: none)", 0, 100)
            .real("bar_diameter", u.bar_diameter, "m", "the bars' diameter", 1e-4, 1.0)
            .real("bar_spacing", u.bar_spacing, "m", "between bar centres, along y", 1e-4, 10.0);
        add_release_parameters(s, "gate", "lifted");
        return s;
    };
    return {.name = name,
            .description = description,
            .parameters = parameters,
            .run = run,
            .indices = {"H_m", "H1_m", "L", "levelling_stop_s", "fibres_passed"}};
}

SceneBuilder ubox_scene_builder() {
    return
        [](const Config& c) -> AnyFlowScene { return ubox_scene(c, read_solver_settings(c, 3)); };
}

} // namespace ecc
