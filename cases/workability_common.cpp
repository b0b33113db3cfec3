#include "cases/workability_common.hpp"

#include "core/error.hpp"

namespace ecc {

ParameterSchema workability_schema(const SolverDefaults& solver, const FibreDefaults& fibres) {
    // The implicit viscous step by default: the explicit one's viscous limit (model.md
    // section 6, ~2e-7 s at mu_0 = 1000 mu_B) would take ~1e8 steps for a 12.5 s run. Its
    // agreement tests: tests/validation/test_bingham_channel.cpp (explicit and implicit
    // steady channel profiles 6e-6 apart), tests/verification/test_channel_flows.cpp (the
    // implicit one within the Bingham targets at H = 80 dx) and the slump agreement tests
    // (tests/slump_agreement_support.hpp: final spreads 5e-5 and 2e-4 apart).
    SolverDefaults ecc_solver = solver;
    ecc_solver.viscosity_solver = "implicit";
    ecc_solver.viscous_form = "pair";
    // The implicit incompressible pressure by default (incompressible.md), with the
    // incremental splitting; the symmetric gradient at acceleration_cfl 0.03 unless the case
    // takes with_large_time_step (below). At 0.03: dt 0.74 ms at rest in the U-box against
    // the acoustic 68-82 us. Its agreement (perf/incompressible/README.md, "The default"):
    // the U-box's H within 1.3 % of the weakly compressible step's at 0.5 s; slump-2d
    // within 1 % of it at dx = 4 mm, and 1.7 % short of the plastic heap at its default
    // dx; a viscous current within 4 % of Huppert's law
    // (tests/verification/test_viscous_current.cpp). It misses slump-mini-2d: 7.3 % less
    // spread than the weakly compressible step.
    ecc_solver.pressure_solver = "implicit";
    ecc_solver.pressure_splitting = "incremental";
    ParameterSchema s;
    add_solver_parameters(s, ecc_solver);
    add_fibre_parameters(s, fibres);
    s.integer("seed", 1, "seed of the fibre draws", 0, 4294967295.0);
    add_flow_stop_parameters(s);
    return s;
}

SolverDefaults with_large_time_step(SolverDefaults solver) {
    // Measured against the symmetric gradient at 0.03 (perf/incompressible/README.md, "The
    // larger step of the gated cases"): the U-box's H 3.4 % lower at 0.5 s and 0.5 % at
    // 2 s (2.1 % below the weakly compressible step's at 0.5 s), the V-funnel holding
    // alike, the beam's mould filling up to 4 % faster. The cones keep the symmetric
    // gradient at 0.03: with a cone lifted at 0.1 m/s, slump-2d's fill leaves the plate
    // under the rim at 6 m/s by 0.08 s at 0.1 (the symmetric gradient at 0.1 stops there
    // too).
    solver.pressure_gradient = "corrected";
    solver.acceleration_cfl = 0.1;
    return solver;
}

void add_release_parameters(ParameterSchema& s, const std::string& part,
                            const std::string& how_it_moves) {
    s.real(part + "_removal_time", 0.0, "s", "when the " + part + " is taken away", 0.0, 1e4)
        .real(part + "_speed", 0.0, "m/s",
              "0: the " + part + " is removed instantly; else it is " + how_it_moves +
                  " at this speed, then removed",
              0.0, 100.0);
}

PartRelease read_release(const Config& c, const std::string& part) {
    return {c.real(part + "_removal_time"), c.real(part + "_speed")};
}

template <int D>
FlowScene<D> workability_scene(const SceneGeometry<D>& geometry, const Config& c,
                               const SolverSettings& s) {
    return assemble_flow_scene<D>(geometry, s, read_fibre_parameters(c),
                                  static_cast<std::uint64_t>(c.integer("seed")));
}

void require(bool condition, const std::string& message) {
    if (!condition) {
        throw InputError(message);
    }
}

template <int D>
std::shared_ptr<FlowStopDetector> watch_flow_stop(FlowMeasurements<D>& m, const Config& c,
                                                  const FlowScene<D>& scene) {
    auto detector =
        std::make_shared<FlowStopDetector>(read_flow_stop_criterion(c), release_time(scene.parts));
    add_step_observer<D>(
        m,
        [detector](const FlowSolver<D>& solver) {
            detector->observe(solver.time(), largest_speed<D>(solver.fluid()));
        },
        [detector](std::vector<Real>& state) { detector->save(state); },
        [detector](MeasureStateReader& state) { detector->restore(state); });
    m.stop_when = [detector](const FlowSolver<D>&) { return detector->stopped(); };
    return detector;
}

template FlowScene<2> workability_scene<2>(const SceneGeometry<2>&, const Config&,
                                           const SolverSettings&);
template FlowScene<3> workability_scene<3>(const SceneGeometry<3>&, const Config&,
                                           const SolverSettings&);
template std::shared_ptr<FlowStopDetector> watch_flow_stop<2>(FlowMeasurements<2>&, const Config&,
                                                              const FlowScene<2>&);
template std::shared_ptr<FlowStopDetector> watch_flow_stop<3>(FlowMeasurements<3>&, const Config&,
                                                              const FlowScene<3>&);

} // namespace ecc
