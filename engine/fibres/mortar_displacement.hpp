#pragma once
// Fibre particles that displace mortar (fibre_mass = displaced_mortar; issue 37 item 2): each
// fibre particle, carrying a mortar particle's mass, takes the place of the mortar particle
// nearest to it, so that the fill holds the test's volume of material (model.md section 5
// adds the fibre particles to the lattice: about 14 % more material at V_f = 2 % and 7
// particles a fibre).
#include <cstddef>

#include "particles/particles.hpp"

namespace ecc {

// Removes, for each fibre particle from `first_fibre_particle` on in index order, the mortar
// particle nearest to it that is still there (ties: the lower index). Serial and
// deterministic. Mortar particles before `first_fibre_particle` only are candidates; the
// fibre particles must be the last ones. Returns the number removed (the fibre particles',
// or fewer when the mortar runs out). Ids are renumbered (Particles::erase).
template <int D>
std::size_t displace_nearest_mortar(Particles& particles, ParticleIndex first_fibre_particle,
                                    Real spacing);

} // namespace ecc
