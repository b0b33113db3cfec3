// Casting into a mould (cases.md): a funnel box over an open mould, its bottom a lid
// removed at t = 0; the fill falls into the mould and flows along it until the flow stops
// (or t_end = 20 s). Then the fibres in the specimen (the mould's inside up to its depth
// T) go through the sections analysis of bridging.md (measure/specimen_sections.hpp, as
// `ecc_engine analyse` does): its report is written into <out>/analysis.
//
// Monitors: mould_fraction (of the fill's mass below the lid). Indices: mould_fraction,
// flow_stopped, flow_stop_s; from the analysis: sections_fibres (fibres wholly inside the
// specimen: the fibres analysed), sections_orientation_factor_mean (over the sections some
// fibre crosses), sections_peak_stress_mean_Pa and sections_peak_stress_min_Pa.
// 2D (slab-2d): the specimen is taken one spacing dx thick in y (the 2D run is per unit
// depth, so its theoretical fibre counts only scale with that choice).
#include "cases/casting_case.hpp"

#include <fmt/format.h>

#include "bridging/material.hpp"
#include "cases/workability_common.hpp"
#include "measure/discharge.hpp"
#include "measure/specimen_sections.hpp"

namespace ecc {

namespace {

FunnelMould read_casting(const Config& c, int dimension) {
    FunnelMould f;
    f.mould_length = c.real("mould_length");
    f.mould_depth = c.real("mould_depth");
    f.funnel_length = c.real("funnel_length");
    if (dimension == 3) {
        f.mould_width = c.real("mould_width");
        f.funnel_width = c.real("funnel_width");
        require(f.funnel_width < f.mould_width,
                fmt::format("funnel_width: {} m must be less than mould_width {} m", f.funnel_width,
                            f.mould_width));
    }
    f.fill_height = c.real("fill_height");
    f.lid_height = c.real("lid_height");
    f.casting = c.text("casting") == "end" ? CastingPosition::end : CastingPosition::middle;
    f.lid = read_release(c, "lid");
    require(f.funnel_length < f.mould_length,
            fmt::format("funnel_length: {} m must be less than mould_length {} m", f.funnel_length,
                        f.mould_length));
    require(f.lid_height > f.mould_depth,
            fmt::format("lid_height: {} m must be above mould_depth {} m", f.lid_height,
                        f.mould_depth));
    const Real vf = c.real("fibre_volume_fraction");
    require(bridging::tabulated_interface(vf).has_value(),
            fmt::format("fibre_volume_fraction: {} has no tabulated interface for the sections "
                        "analysis (0.001, 0.005, 0.02)",
                        vf));
    return f;
}

template <int D>
FlowScene<D> casting_scene(const Config& c, const SolverSettings& s) {
    return workability_scene<D>(funnel_mould_geometry<D>(read_casting(c, D), s.dx), c, s);
}

// The specimen (the mould's inside up to its depth T; 2D: one spacing dx thick) and the
// analysis's keys.
SpecimenAnalysis casting_analysis(const Config& c, int dimension) {
    const FunnelMould casting = read_casting(c, dimension);
    SpecimenAnalysis a;
    a.dimension = dimension;
    a.fibre_length = c.real("fibre_length");
    a.inputs.box = casting.specimen(dimension == 3 ? casting.mould_width
                                                   : read_solver_settings(c, dimension).dx);
    a.inputs.options.section_spacing = c.real("section_spacing");
    a.inputs.options.layer_spacing = c.real("layer_spacing");
    a.inputs.options.material = bridging::yang2008_material(c.real("fibre_volume_fraction"));
    a.inputs.source = {{"case", c.case_name()}};
    return a;
}

template <int D>
void run_casting(RunContext& context) {
    const Config& c = context.config;
    const SolverSettings s = read_solver_settings(c, D);
    const FunnelMould casting = read_casting(c, D);
    FlowScene<D> scene = casting_scene<D>(c, s);
    const Real lid = casting.lid_height;
    analysis::SectionsReportInputs inputs = casting_analysis(c, D).inputs;
    const std::filesystem::path out = context.out_dir / "analysis";

    FlowMeasurements<D> m;
    m.columns = {"mould_fraction"};
    m.sample = [=](const FlowSolver<D>& solver) {
        return std::vector<Real>{1 - fraction_above<D>(solver.fluid(), lid)};
    };
    const auto stop = watch_flow_stop<D>(m, c, scene);
    m.finish = [=](const FlowSolver<D>& solver, RunSummary& summary) mutable {
        summary.indices["mould_fraction"] = 1 - fraction_above<D>(solver.fluid(), lid);
        record_flow_stop(*stop, summary);
        inputs.source["time_s"] = solver.time();
        analyse_specimen(solver.fluid(), inputs, out, summary);
    };
    run_flow<D>(context, std::move(scene), s, m);
}

} // namespace

CaseDefinition casting_case(const CastingCaseDefaults& d) {
    auto parameters = [d] {
        SolverDefaults solver = with_large_time_step(default_solver_settings(d.dimension));
        solver.t_end = 20;
        solver.output_interval = d.output_interval;
        FibreDefaults fibres = default_fibre_parameters(d.dimension);
        fibres.count = d.fibre_count;
        ParameterSchema s = workability_schema(solver, fibres);
        const FunnelMould& f = d.casting;
        s.real("mould_length", f.mould_length, "m", "the mould along x", 1e-3, 100.0);
        if (d.dimension == 3) {
            s.real("mould_width", f.mould_width, "m", "the mould along y", 1e-3, 100.0);
        }
        s.real("mould_depth", f.mould_depth, "m", "T: the specimen's depth", 1e-3, 10.0)
            .real("funnel_length", f.funnel_length, "m", "the funnel box's inside along x", 1e-3,
                  100.0);
        if (d.dimension == 3) {
            s.real("funnel_width", f.funnel_width, "m", "the funnel box's inside along y", 1e-3,
                   100.0);
        }
        s.real("fill_height", f.fill_height, "m", "the funnel box's fill height", 1e-3, 100.0)
            .real("lid_height", f.lid_height, "m", "the funnel's lid above the mould floor", 1e-3,
                  100.0)
            .choice("casting", "end", {"end", "middle"},
                    "the funnel over the mould's end wall x = 0, or over its middle")
            .real("section_spacing", 2e-3, "m", "s_x of the sections analysis (bridging.md)", 1e-5,
                  1.0)
            .real("layer_spacing", 4e-3, "m", "s_z of the sections analysis (bridging.md)", 1e-5,
                  1.0);
        add_release_parameters(s, "lid", "moved down");
        return s;
    };
    return {
        .name = d.name,
        .description = d.description,
        .parameters = parameters,
        .run = d.dimension == 2 ? std::function<void(RunContext&)>(run_casting<2>) : run_casting<3>,
        .specimen_analysis =
            [dimension = d.dimension](const Config& c) { return casting_analysis(c, dimension); },
    };
}

SceneBuilder casting_scene_builder(int dimension) {
    return [dimension](const Config& c) -> AnyFlowScene {
        if (dimension == 2) {
            return casting_scene<2>(c, read_solver_settings(c, 2));
        }
        return casting_scene<3>(c, read_solver_settings(c, 3));
    };
}

} // namespace ecc
