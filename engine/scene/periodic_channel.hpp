#pragma once
// A 2D channel between two plates, periodic along x (the Poiseuille and Couette
// verification flows): fluid on the lattice of [0, L] x [0, H], one row of boundary
// particles on each plate at z = 0 and z = H with the fluid's x positions (so the rows do
// not repeat at the ends of the period), the bottom plate at rest, the top plate at rest or
// sliding along x at a constant speed.
#include "core/real.hpp"
#include "solver/flow_scene.hpp"
#include "sph/equation_of_state.hpp"

namespace ecc {

struct ChannelGeometry {
    Real length = 0;    // L: the period along x, m
    Real height = 0;    // H: the gap between the plates, m
    Real dx = 0;        // particle spacing, m
    Real top_speed = 0; // the top plate's velocity along x, m/s
};

// The scene of a channel at uniform density rho0 (no gravity across it); body_force is
// left at zero for the case to set. dummy_layers > 0: each plate is that many rows of dummy
// particles behind it (boundary/dummy_sampling.hpp) instead of one row on it.
FlowScene<2> periodic_channel_2d(const ChannelGeometry& channel, const TaitEquationOfState& eos,
                                 Real smoothing_length, int dummy_layers = 0);

} // namespace ecc
