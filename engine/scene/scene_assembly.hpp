#pragma once
// From a geometry builder's output to the scene the solver runs (cases.md, model.md
// sections 3-5): the boundary parts with their motions, the mortar lattice over the fill
// region with its hydrostatic density, the fibres drawn in the same region, and the domain.
#include <cstdint>
#include <optional>

#include "fibres/fibre_parameters.hpp"
#include "scene/scene_geometry.hpp"
#include "solver/flow_scene.hpp"
#include "solver/solver_settings.hpp"

namespace ecc {

// The domain is the box around every boundary particle over its whole motion and the fill
// region, widened by 4h on every side (a particle leaving it stops the run).
// With wall_model = dummy every part's surface becomes dummy layers (an open box its lattice
// shell). `fibres`: none for a mortar-only fill. Fibres are drawn with `seed`
// (fibre_generation.hpp).
template <int D>
FlowScene<D> assemble_flow_scene(const SceneGeometry<D>& geometry, const SolverSettings& settings,
                                 const std::optional<FibreParameters>& fibres, std::uint64_t seed);

} // namespace ecc
