#pragma once
// What a flow case builds and hands to the solver: the fluid (mortar and fibre particles),
// the boundary particles and their moving parts, the domain, and the reference heights
// the equation of state and the wall force need.
#include <array>
#include <optional>
#include <vector>

#include "boundary/boundary_particles.hpp"
#include "boundary/motion.hpp"
#include "core/real.hpp"
#include "fibres/fibre_parameters.hpp"
#include "particles/particles.hpp"

namespace ecc {

template <int D>
struct FlowScene {
    Particles fluid{D};
    BoundaryParticles walls{D};
    std::vector<BoundaryPart> parts;
    // The domain: the cell grid covers it, and a particle leaving it stops the run.
    std::array<Real, D> lower{};
    std::array<Real, D> upper{};
    // Axes along which the domain repeats with period upper - lower (channel flows); the
    // boundary particles of a periodic scene must not repeat at both ends of the period.
    std::array<bool, D> periodic{};
    Real fill_height = 0;             // H_ref: the fill's height above fill_bottom (c0, eps_z), m
    Real fill_bottom = 0;             // the vertical coordinate of the fill's bottom, m
    std::array<Real, D> body_force{}; // gravity, or a driving acceleration, m/s^2
    // The fibres' material, when the fluid carries fibres (their links are in fluid.links).
    std::optional<FibreParameters> fibres;
};

} // namespace ecc
