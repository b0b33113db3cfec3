#pragma once
// The validation stage of a flow run: the scene a case built, checked against its settings
// before the solver allocates its fields or anything is written. Each failure throws an
// InputError whose one line names the key or keys to change.
#include "solver/flow_scene.hpp"
#include "solver/solver_settings.hpp"

namespace ecc {

// A fill of fewer mortar particles measures nothing (a dam break of 2 particles has no
// front); the run is refused, naming dx.
inline constexpr std::size_t min_fluid_particles = 50;

// Checks: at least min_fluid_particles mortar particles; at least one boundary particle in
// every part; a sound speed c0 = coef_c sqrt(g H_ref) that is positive and finite (the
// acoustic time-step limit); the memory the run will need for its particles and cells
// (core/machine_memory.hpp) within the machine's; a cell grid the domain, h and the
// periodic axes admit.
template <int D>
void check_flow_scene(const FlowScene<D>& scene, const SolverSettings& settings);

} // namespace ecc
