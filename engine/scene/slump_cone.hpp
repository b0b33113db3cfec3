#pragma once
// The slump-flow test (cases.md, "Slump flow"): a cone frustum standing on a flat plate,
// filled, and lifted vertically. 3D: the cone's lateral surface (normals toward the axis)
// on a square plate; 2D: the cone's two walls as segments on a plate segment. The plate is
// centred on the cone's axis (x = y = 0), its top at z = 0.
//
// Parts: "plate" (stationary) and "cone" (lifted at lift_speed from t = 0 over
// lift_clearance metres, then removed). Fill: the lattice cells of the cone whose centres
// lie at least dx/2 inside its wall (measured horizontally, as the lattice cells of a
// vertical wall do) and above the plate, up to the cone's top; the lattice is centred on
// the axis.
#include "scene/scene_geometry.hpp"

namespace ecc {

struct SlumpCone {
    Real top_diameter = 0.1;    // m
    Real bottom_diameter = 0.2; // d0, m
    Real height = 0.3;          // m
    Real plate_width = 1.0;     // the plate's side (3D) or length (2D), m
    Real lift_speed = 0.1;      // m/s
    Real lift_clearance = 0.3;  // m lifted before the cone is removed
};

template <int D>
SceneGeometry<D> slump_cone_geometry(const SlumpCone& cone, Real dx);

} // namespace ecc
