#pragma once
// The U-box (cases.md, "U-box"; 3D): two chambers side by side along x, each
// chamber_length (x) by width (y), height tall, separated by a partition `partition`
// thick whose bottom opening_height is a gate opening. In the opening stand bar_count
// vertical reinforcing bars of bar_diameter, centres bar_spacing apart along y, centred in y,
// on the partition's mid-plane. A gate on the partition's chamber-1 face closes the
// opening until it is released. Chamber 1 is x in [0, chamber_length], chamber 2
// x in [chamber_length + partition, 2 chamber_length + partition]; y in [0, width]; the
// floor at z = 0.
//
// Parts: "box" (floor and outer walls, open top), "partition" (its two faces above the
// opening and the opening's ceiling), "gate" (released per `gate`: removed, or lifted at
// its speed by the opening's height, then removed) and, with bars, "bars" (cylinders,
// normals outward). The gate stands in the partition's chamber-1 face; bars thicker than
// the partition reach through that plane. Fill: chamber 1 to fill_height, whole lattice
// cells, centred across x and y (particles dx/2 from the walls and the bars' surfaces).
#include <vector>

#include "scene/scene_geometry.hpp"

namespace ecc {

struct UBox {
    Real chamber_length = 0.1; // m (x)
    Real width = 0.14;         // m (y)
    Real height = 0.4;         // m
    Real partition = 0.01;     // m (x)
    Real opening_height = 0.19;
    Real fill_height = 0.3; // H0, m
    int bar_count = 3;
    Real bar_diameter = 0.013;
    Real bar_spacing = 0.043; // between bar centres, m
    PartRelease gate;

    Real chamber2_lower_x() const { return chamber_length + partition; }
    Real chamber2_upper_x() const { return 2 * chamber_length + partition; }
    // The bars' centres (x, y) on the partition's mid-plane.
    std::vector<std::array<Real, 2>> bar_centres() const;
};

SceneGeometry<3> u_box_geometry(const UBox& box, Real dx);

} // namespace ecc
