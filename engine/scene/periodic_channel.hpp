#pragma once
// A channel between two plates, periodic along x (and in 3D along y): the Poiseuille and
// Couette verification flows. Fluid on the lattice of [0, L] x [0, H] (3D: [0, L] x [0, W]
// x [0, H]), one layer of boundary particles on each plate at z = 0 and z = H with the
// fluid's lattice positions across it (so the rows do not repeat at the ends of the
// period), the bottom plate at rest, the top plate at rest or sliding along x at a
// constant speed.
#include "core/real.hpp"
#include "solver/flow_scene.hpp"
#include "sph/equation_of_state.hpp"

namespace ecc {

struct ChannelGeometry {
    Real length = 0;    // L: the period along x, m
    Real width = 0;     // W: the period along y (3D only), m
    Real height = 0;    // H: the gap between the plates, m
    Real dx = 0;        // particle spacing, m
    Real top_speed = 0; // the top plate's velocity along x, m/s
};

// The scene of a channel at uniform density rho0 (no gravity across it); body_force is
// left at zero for the case to set. dummy_layers > 0: each plate is that many layers of
// dummy particles behind it (boundary/dummy_sampling.hpp) instead of one layer on it.
template <int D>
FlowScene<D> periodic_channel(const ChannelGeometry& channel, const TaitEquationOfState& eos,
                              Real smoothing_length, int dummy_layers = 0);

} // namespace ecc
