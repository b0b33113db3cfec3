#pragma once
// The slump-flow spread (cases.md, "Slump flow"): the spread diameter d of the material on
// the plate, and the deformability index Gamma = (d^2 - d0^2) / d0^2.
//
// "On the plate": the mortar and fibre particles less than the support 2h above the plate's
// top, the reach of its repulsive force (model.md section 4). A particle resting on the plate
// is held up by that force, so it sits inside the reach; at the heap's thin edge the layer
// stands 2.2 spacings up (`slump-2d`), where the earlier bound of two spacings lost a quarter
// of the spread. An extent along an axis is the largest minus the smallest coordinate of
// those particles plus dx (each particle stands for a cell of width dx, as the lattice fill
// made them). 2D: d is the extent along x; 3D: the mean of the extents along x and y (two
// perpendicular diameters, as the test is read). 0 with no particle on the plate.
#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

template <int D>
Real spread_diameter(const Particles& p, Real plate_z, Real support, Real dx);

inline Real deformability_index(Real d, Real d0) {
    return (d * d - d0 * d0) / (d0 * d0);
}

} // namespace ecc
