#pragma once
// Wall sampling (model.md section 4): geometric primitives sampled into one layer of
// boundary particles at spacing r0 = dx, each with its unit normal pointing into the
// fluid, its tangents and the spacings to its neighbours along them.
//
// Choices where model.md is silent:
// - Spacing. An edge of length L gets n = max(1, round(L / r0)) intervals and n + 1
//   particles, both ends included, at the exact spacing L / n (so a wall's end particle
//   sits on its end point whatever L / r0 is).
// - Ends. At a particle with no neighbour on one side (a segment's or rectangle's edge),
//   the spacing on that side is the regular spacing L / n, so the tangential window
//   P(xi) still covers the half-spacing beyond the end, where the corner is.
// - Corners are duplicated, one particle per wall, each with its own wall's normal: every
//   wall includes its edge rows (model.md section 4).
// - Curved surfaces (cylinder, frustum): rings at the exact slant spacing; each ring has
//   max(3, round(2 pi R / r0)) particles at equal angles, starting at angle 0 (+x), and
//   its azimuthal spacing is the arc length 2 pi R / count. Their ends are open (no caps).
//
// Orientation: a flat primitive takes `toward_fluid`, any vector with a positive
// component along the side the fluid is on; the normal is the unit normal on that side
// (std::invalid_argument if the vector lies in the wall). 2D primitives use components 0
// and 1 (x and the vertical z) of every Vec3.
#include <vector>

#include "boundary/boundary_particles.hpp"
#include "boundary/vec3.hpp"
#include "core/real.hpp"

namespace ecc {

enum class SurfaceFacing { outward, inward };

// Number of intervals an edge of `length` gets at the target `spacing`.
int sample_intervals(Real length, Real spacing);

// 2D line segment from a to b. Tangent t1 = (b - a)/|b - a|.
std::vector<BoundarySample> sample_segment(const Vec3& a, const Vec3& b, Real spacing,
                                           const Vec3& toward_fluid);

// 3D planar rectangle origin + s edge1 + u edge2, s, u in [0, 1]; edge1 and edge2 must be
// perpendicular. Tangents t1 = edge1/|edge1|, t2 = edge2/|edge2|.
std::vector<BoundarySample> sample_rectangle(const Vec3& origin, const Vec3& edge1,
                                             const Vec3& edge2, Real spacing,
                                             const Vec3& toward_fluid);

// 3D axis-aligned rectangle in the plane x[normal_axis] = lower[normal_axis] (upper must
// agree on that component), spanning [lower, upper] on the other two axes; the fluid is on
// the side fluid_side (+1 or -1) along normal_axis. t1, t2 follow the two other axes in
// cyclic order (normal_axis + 1, normal_axis + 2).
std::vector<BoundarySample> sample_axis_aligned_rectangle(int normal_axis, int fluid_side,
                                                          const Vec3& lower, const Vec3& upper,
                                                          Real spacing);

// 3D lateral surface of a vertical cone frustum: radius bottom_radius at base_centre[2],
// top_radius at base_centre[2] + height. t1 is azimuthal, t2 runs up the slant; the normal
// points away from the axis (outward) or toward it (inward: the slump cone's material).
std::vector<BoundarySample> sample_cone_frustum(const Vec3& base_centre, Real bottom_radius,
                                                Real top_radius, Real height, Real spacing,
                                                SurfaceFacing facing);

// 3D vertical cylinder surface (a reinforcing bar: outward, into the fluid around it).
std::vector<BoundarySample> sample_vertical_cylinder(const Vec3& base_centre, Real radius,
                                                     Real height, Real spacing,
                                                     SurfaceFacing facing);

// 3D planar polygon (the V-funnel's front and back faces: its tapering trapezoid and the
// outlet section below it in one piece), vertices in order around it. Sampled in rows:
// t1 = the direction of the first edge (vertices[1] - vertices[0]), t2 the in-plane unit
// vector perpendicular to it on the polygon's side; the polygon's extent along t2 gets
// n = sample_intervals(extent) row spacings and n + 1 rows, both extreme rows included; each
// row is the polygon's chord at its height, sampled as a segment (both ends on the outline,
// at its own exact spacing, which is that row's t1 spacing). Every row must meet the polygon
// in one interval (true for convex polygons and for the funnel's face); vertices must be
// coplanar (std::invalid_argument otherwise, or for fewer than three).
std::vector<BoundarySample> sample_planar_polygon(const std::vector<Vec3>& vertices, Real spacing,
                                                  const Vec3& toward_fluid);

// Open box, normals inward: 2D floor z = lower[1] on [lower[0], upper[0]] plus the two
// walls x = lower[0], x = upper[0] up to upper[1]; 3D floor z = lower[2] plus the four walls
// up to upper[2]. Floor first, then the walls.
std::vector<BoundarySample> sample_open_box_2d(const Vec3& lower, const Vec3& upper, Real spacing);
std::vector<BoundarySample> sample_open_box_3d(const Vec3& lower, const Vec3& upper, Real spacing);

} // namespace ecc
