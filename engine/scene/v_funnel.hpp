#pragma once
// The mortar V-funnel (cases.md, "V-funnel"; 3D): a funnel of constant depth (y) whose
// width (x) tapers from top_width to outlet_width over taper_height, then a straight
// outlet section outlet_height high closed at its bottom by a lid; below it a container box
// whose rim is rim_gap below the lid. The funnel is centred on x = y = 0; the container
// (length x, width y) is centred under it, its floor at z = 0.
//
// Parts: "funnel" (its front and back faces, planar polygons, the two tapering walls and
// the two outlet walls; stationary), "lid" (released per `lid`: removed, or moved down at
// its speed over 4 dx, beyond the kernel support, then removed) and "container"
// (stationary). Fill: the funnel to the top, lattice cells whose centres lie at least dx/2
// inside its walls (measured along the lattice axes, as for a wall parallel to them),
// centred across x and y, standing on the lid.
#include "scene/scene_geometry.hpp"

namespace ecc {

struct VFunnel {
    Real top_width = 0.27;    // m (x)
    Real outlet_width = 0.03; // m (x)
    Real depth = 0.03;        // m (y)
    Real taper_height = 0.24; // m
    Real outlet_height = 0.03;
    Real container_length = 0.3; // m (x)
    Real container_width = 0.15; // m (y)
    Real container_height = 0.15;
    Real rim_gap = 0.05; // from the container's rim up to the lid, m
    PartRelease lid;

    Real lid_z() const { return container_height + rim_gap; } // the outlet plane
    Real neck_z() const { return lid_z() + outlet_height; }
    Real top_z() const { return neck_z() + taper_height; }
};

SceneGeometry<3> v_funnel_geometry(const VFunnel& funnel, Real dx);

} // namespace ecc
