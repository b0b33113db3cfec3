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
// first-layer dummy (depth < dx) by more than the face margin dx / 2, where it no longer
// sees the wall (boundary/dummy_sampling.hpp), and by less than dx (psi = (x - x_w) . n_w
// between depth - dx and depth - dx / 2: the fluid on the other face of a sheet one dx
// thick, the slump cone's, is further), and within half the dummy's spacings of it along
// its tangents (the first layer tiles the face: this catches a particle past most of it),
// unless another first-layer dummy within the support whose patch it is in still holds it
// (it is less than dx / 2 behind that one's face: in the corner where two faces meet, the
// slump cone's rim and its inner face). The holding dummy may be further than the one it
// is behind: at the U-box partition's lower edge, a particle 2 mm in front of the
// partition's face lies in the patch of the bottom face's edge row (its samples are on the
// edge, their patch reaches dx / 2 past it), and the face's dummy holding it is 1.23 dx
// away.
// Only the first layer, and only across its own patch of face: a thin solid's deeper
// layers reach through it to the other side, and a face's plane runs on past its edges,
// where other fluid is.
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
