#pragma once
// Fibre particles held off the solids (dummy walls, walls.md section 1). A dummy wall holds
// a particle by its pressure, a force on the particle's volume; a fibre particle of
// fibre_mass = own_volume has ~3e-5 of a mortar particle's (the U-box's), and its links
// carry the fibre's tension. A tensioned fibre wrapped on a bar (the U-box's) is so pulled
// through it, which the flow's pressure cannot stop. A fibre is a solid: its contact with the
// formwork is a unilateral constraint. After each step, a fibre particle that is behind a
// solid's surface (the face of a first-layer dummy, dx / 2 in front of it, within that
// dummy's patch) by less than the face margin dx / 2 is moved back onto the surface along
// the dummy's normal, and its velocity into the wall (relative to the wall's) is removed:
// an inelastic, frictionless contact. The fibre's radius (20 um for PVA) is far below dx,
// so the surface itself is the contact.
//
// The surface's edges follow the crossing check (solver/stability_check.hpp): a face's
// patch reaches dx / 2 past its edge, so a particle in front of one face of a convex edge
// can lie in the other face's patch, behind its plane, without being in the solid. A
// particle in front of (or on) any first-layer face whose patch it is in is held by that
// face and is not moved. A particle deeper than dx / 2 is past the contact's reach: the
// crossing check stops the run there, as for mortar.
#include <array>
#include <cstddef>

#include "boundary/boundary_particles.hpp"
#include "core/real.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"

namespace ecc {

// Moves every fibre particle of `p` that is behind a dummy face (above) back onto it and
// removes its velocity into the wall; the walls at their current positions, sorted into
// `wall_grid`. Returns the number of fibre particles moved. Each particle is treated on
// its own, so the result does not depend on the number of threads.
template <int D>
std::size_t hold_fibres_off_walls(Particles& p, const BoundaryParticles& walls,
                                  const CellGrid<D>& wall_grid, Real spacing);

} // namespace ecc
