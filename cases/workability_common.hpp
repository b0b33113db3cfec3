#pragma once
// What the workability tests and castings share (cases.md): their common keys (the solver
// keys with the ECC defaults of model.md, the fibre keys, seed, the flow-stop criterion),
// the release keys of a lid or gate, the scene assembly with the fibres, and the one
// flow-stop watch that ends every such run early.
#include <memory>
#include <string>

#include "config/config.hpp"
#include "fibres/fibre_parameters.hpp"
#include "measure/flow_stop.hpp"
#include "run/flow_run.hpp"
#include "scene/scene_assembly.hpp"
#include "solver/solver_settings.hpp"

namespace ecc {

// The solver keys (defaults `solver`, with viscosity_solver = implicit and viscous_form =
// pair), the fibre keys (defaults `fibres`), seed (the fibre draws), flow_stop_speed and
// flow_stop_duration.
ParameterSchema workability_schema(const SolverDefaults& solver, const FibreDefaults& fibres);

// The defaults of the cases whose gate or lid goes at once (the U-box, the V-funnel, the
// castings): the implicit step with the corrected gradient at acceleration_cfl = 0.1, 3.3
// times the default's dt.
SolverDefaults with_large_time_step(SolverDefaults solver);

// <part>_removal_time (s) and <part>_speed (m/s, 0: removed instantly) of a lid or gate.
void add_release_parameters(ParameterSchema& schema, const std::string& part,
                            const std::string& how_it_moves);
PartRelease read_release(const Config& config, const std::string& part);

// The scene from a geometry with the case's fibres and seed.
template <int D>
FlowScene<D> workability_scene(const SceneGeometry<D>& geometry, const Config& config,
                               const SolverSettings& settings);

// Throws InputError with `message` (one line naming the key) unless `condition` holds.
void require(bool condition, const std::string& message);

// Watches for the flow to stop (measure/flow_stop.hpp) after every step and ends the run
// when it has; the watch is added behind the observers already set (add_step_observer),
// its state checkpointed with theirs. Call after adding the case's own observers;
// record_flow_stop() in finish reports it.
template <int D>
std::shared_ptr<FlowStopDetector> watch_flow_stop(FlowMeasurements<D>& measurements,
                                                  const Config& config, const FlowScene<D>& scene);

} // namespace ecc
