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
//   lattice fitting the box across (n = sample_intervals(L, dx) cells per axis, both faces
//   on cell boundaries) and dx tall up. Corner dummies take the diagonal normal.
// - dummy_solid_box: a solid box standing in the fluid (dambreak-3d's obstacle) as the
//   lattice of its cells within `layers` of its faces, each dummy with the normal of its
//   nearest face. Its convex edges are filled once, not once per face.
// - dummy_vertical_cylinder: a solid bar as rings at radii R - (k + 1/2) dx, each of
//   round(2 pi r / dx) dummies (one on the axis where that is below one), in rows of the
//   bar's height. Its tangents: vertical, then around the ring.
// - dummy_layers: any other surface (segments, rectangles, polygons, cones, bars), each
//   surface sample extruded along -normal at depths (k + 1/2) dx, k < layers. A thin solid
//   sampled on both faces so gets one set of layers per face. Where two faces meet at a
//   corner of the fluid the extrusion leaves the corner's wedge unfilled (a limitation:
//   the open box fills its own).
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "boundary/boundary_particles.hpp"
#include "boundary/vec3.hpp"
#include "boundary/wall_sampling.hpp"
#include "core/real.hpp"

namespace ecc {

// ceil(2h / dx): the layers that cover the support 2h (3 at h = 1.3 dx, 3 at 1.5 dx).
int dummy_layer_count(Real h, Real dx);

// How far behind a dummy's face a fluid particle may be and still see the dummy: dx / 2.
// A particle pressed onto a wall may pass its face a little; were it then to lose the
// wall's dummies it would fall through. A thin solid wetted on both faces (the U-box's
// partition, 10 mm) keeps the fluid of its other face, which is at least its thickness +
// dx / 2 behind this face, out of reach.
inline Real dummy_face_margin(Real dx) {
    return dx / 2;
}

// Whether r = x_a - x_k lies within half of dummy k's spacings from it along each of its
// tangents: within the patch of face the dummy stands for (a first layer tiles its face).
template <int D>
bool within_dummy_patch(const BoundaryParticles& walls, ParticleIndex k,
                        const std::array<Real, D>& r) {
    for (int j = 0; j < D - 1; ++j) {
        const auto& tangent = j == 0 ? walls.tangent1 : walls.tangent2;
        Real xi = 0;
        for (int d = 0; d < D; ++d) {
            xi += r[d] * tangent[d][k];
        }
        if (!(std::abs(xi) < 0.5 * walls.spacing[spacing_slot(j, xi > 0)][k])) {
            return false;
        }
    }
    return true;
}

// For dummy k and a point at r = x - x_k (r2 = |r|^2): how far the point is behind k's
// face, depth_k - r . n_k, if k is an acting first-layer dummy (depth below `spacing`)
// within the support (r2 < support2) whose patch holds the point; nothing otherwise. The
// crossing check (solver/stability_check.cpp) and the fibre contact
// (boundary/fibre_wall_contact.cpp) read a wall's surface through it.
template <int D>
std::optional<Real> behind_first_layer_face(const BoundaryParticles& walls, ParticleIndex k,
                                            const std::array<Real, D>& r, Real r2, Real spacing,
                                            Real support2) {
    if (walls.acting[k] == 0 || !(walls.depth[k] > 0 && walls.depth[k] < spacing) ||
        !(r2 < support2) || !within_dummy_patch<D>(walls, k, r)) {
        return std::nullopt;
    }
    Real psi = 0;
    for (int d = 0; d < D; ++d) {
        psi += r[d] * walls.normal[d][k];
    }
    return walls.depth[k] - psi;
}

// The open box of wall_sampling.hpp's sample_open_box_2d/3d (dimension 2: components 0 and
// 1, the vertical last), as a dummy shell `layers` thick. Across, the box's cells divide its
// width; up, they are dx tall (the fluid's rows stand on the floor dx apart), so the shell
// reaches the whole number of spacings nearest upper's vertical coordinate.
std::vector<BoundarySample> dummy_open_box(int dimension, const Vec3& lower, const Vec3& upper,
                                           Real dx, int layers);

// A solid box [lower, upper] (3D), wetted outside: the cells within `layers` of a face.
std::vector<BoundarySample> dummy_solid_box(const Vec3& lower, const Vec3& upper, Real dx,
                                            int layers);

// A solid vertical cylinder (a bar, 3D) from base_centre up `height`, wetted outside.
std::vector<BoundarySample> dummy_vertical_cylinder(const Vec3& base_centre, Real radius,
                                                    Real height, Real dx, int layers);

// A 2D segment from a to b, the fluid on toward_fluid's side, as `layers` rows of dummies
// behind it at the centres of its cells (n = sample_intervals cells of length |b - a| / n):
// the rows end dx / 2 inside the segment's ends, so that fluid passing round an end (under
// a lifted cone) does not meet a dummy beyond the solid.
std::vector<BoundarySample> dummy_segment(const Vec3& a, const Vec3& b, Real dx,
                                          const Vec3& toward_fluid, int layers);

// The lateral surface of a vertical cone frustum (wall_sampling.hpp's sample_cone_frustum),
// as `layers` rings of dummies behind it at the centres of its slant cells, each ring with
// the count of its own radius. `facing` is the side the fluid is on.
std::vector<BoundarySample> dummy_cone_frustum(const Vec3& base_centre, Real bottom_radius,
                                               Real top_radius, Real height, Real dx,
                                               SurfaceFacing facing, int layers);

// A horizontal annulus r_inner <= r <= r_outer at base_centre's height (3D), the fluid on
// the side `vertical_side` (+1 above, -1 below), as `layers` rings of dummies behind it at
// the centres of its radial cells: the rim of a thin conical sheet.
std::vector<BoundarySample> dummy_annulus(const Vec3& base_centre, Real r_inner, Real r_outer,
                                          Real dx, int vertical_side, int layers);

// Every surface sample extruded into `layers` dummies behind it (2D samples: components 0
// and 1).
std::vector<BoundarySample> dummy_layers(const std::vector<BoundarySample>& surface, Real dx,
                                         int layers);

} // namespace ecc
