#pragma once
// The checks after every step that stop a run going unstable (a NaN, a density blow-up, a
// particle through a wall or out of the domain) with a diagnosis naming the particle.
#include <array>
#include <optional>
#include <string>

#include "boundary/boundary_particles.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"

namespace ecc {

struct Instability {
    std::string reason; // short, for the summary's status: "stopped: <reason>"
    std::string detail; // one line naming the particle, its kind, position
    ParticleIndex particle;
};

struct StabilityLimits {
    Real rho0 = 1000;
    Real min_density_ratio = 0.5;
    Real max_density_ratio = 2.0;
    Real spacing = 0; // dx: where a dummy wall's first layer is (below)
};

// The first problem found, scanning particles in index order (deterministic), or nothing.
// Dummy walls (depth > 0): a particle has crossed a wall if it is behind the face of a
// first-layer dummy (depth < dx), by less than dx (psi = (x - x_w) . n_w between -dx/2 and
// depth), and within dx/2 of the dummy across its normal (the first layer tiles the face
// at ~dx: this catches a particle past most of it). Only the first layer, and only across
// its own patch of face: a thin solid's deeper layers reach through it to the other side,
// and a face's plane runs on past its edges, where other fluid is.
// Repulsive walls (depth 0): a particle has crossed a wall if it is behind its nearest acting
// boundary particle within the grid's support (psi < 0) and within that particle's
// footprint, |xi| < D_b along each tangent (the spacing to the next boundary particle on
// xi's side: where the wall force acts, model.md section 4). Past the end of a wall (the
// rim of a lifted cone, the edge of a gate) a particle may be behind the last boundary
// particle's plane without having crossed anything.
template <int D>
std::optional<Instability>
check_stability(const Particles& fluid, const StabilityLimits& limits,
                const std::array<Real, D>& lower, const std::array<Real, D>& upper,
                const BoundaryParticles& walls, const CellGrid<D>& wall_grid);

} // namespace ecc
