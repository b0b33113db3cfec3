#pragma once
// Dummy-particle layers (walls.md section 1): the solid behind a wetted surface filled with
// particles on a lattice of spacing ~dx, as many layers as cover the kernel support, the
// first layer dx/2 behind the surface, so that fluid and wall tile space without a gap.
// Each dummy keeps the normal of the face it lies behind (pointing into the fluid); its
// tangents and spacings (a surface sample's, or the lattice's) are unused by the dummy wall.
//
// Two ways to make them:
// - dummy_open_box: the open box (the tanks, the U-box, the moulds) as a lattice shell of
//   `layers` cells below its floor and outside its walls, edges and corners filled, the
//   lattice fitting the box (n = sample_intervals(L, dx) cells per axis, both faces on
//   cell boundaries). Corner dummies take the diagonal normal.
// - dummy_solid_box: a solid box standing in the fluid (dambreak-3d's obstacle) as the
//   lattice of its cells within `layers` of its faces, each dummy with the normal of its
//   nearest face. Its convex edges are filled once, not once per face.
// - dummy_vertical_cylinder: a solid bar as rings at radii R - (k + 1/2) dx, each of
//   round(2 pi r / dx) dummies (one on the axis where that is below one), in rows of the
//   bar's height.
// - dummy_layers: any other surface (segments, rectangles, polygons, cones, bars), each
//   surface sample extruded along -normal at depths (k + 1/2) dx, k < layers. A thin solid
//   sampled on both faces so gets one set of layers per face. Where two faces meet at a
//   corner of the fluid the extrusion leaves the corner's wedge unfilled (a limitation:
//   the open box fills its own).
#include <vector>

#include "boundary/boundary_particles.hpp"
#include "boundary/vec3.hpp"
#include "core/real.hpp"

namespace ecc {

// ceil(2h / dx): the layers that cover the support 2h (3 at h = 1.3 dx, 3 at 1.5 dx).
int dummy_layer_count(Real h, Real dx);

// The open box of wall_sampling.hpp's sample_open_box_2d/3d (dimension 2: components 0 and
// 1, the vertical last), as a dummy shell `layers` thick, up to upper's vertical coordinate.
std::vector<BoundarySample> dummy_open_box(int dimension, const Vec3& lower, const Vec3& upper,
                                           Real dx, int layers);

// A solid box [lower, upper] (3D), wetted outside: the cells within `layers` of a face.
std::vector<BoundarySample> dummy_solid_box(const Vec3& lower, const Vec3& upper, Real dx,
                                            int layers);

// A solid vertical cylinder (a bar, 3D) from base_centre up `height`, wetted outside.
std::vector<BoundarySample> dummy_vertical_cylinder(const Vec3& base_centre, Real radius,
                                                    Real height, Real dx, int layers);

// Every surface sample extruded into `layers` dummies behind it (2D samples: components 0
// and 1).
std::vector<BoundarySample> dummy_layers(const std::vector<BoundarySample>& surface, Real dx,
                                         int layers);

} // namespace ecc
