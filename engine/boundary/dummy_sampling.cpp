#include "boundary/dummy_sampling.hpp"

#include <cmath>
#include <numbers>

namespace ecc {

namespace {

// A unit vector perpendicular to the unit vector n (in 2D: in the x-z plane).
Vec3 perpendicular(const Vec3& n, int dimension) {
    if (dimension == 2) {
        return {-n[1], n[0], 0};
    }
    const Vec3 other = std::abs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 t = cross(n, other);
    return (1 / norm(t)) * t;
}

BoundarySample dummy_at(const Vec3& position, const Vec3& normal, Real depth, int dimension,
                        Real dx) {
    BoundarySample s;
    s.position = position;
    s.normal = normal;
    s.depth = depth;
    s.tangent1 = perpendicular(normal, dimension);
    if (dimension == 3) {
        s.tangent2 = cross(normal, s.tangent1);
        s.spacing = {dx, dx, dx, dx};
    } else {
        s.spacing = {dx, dx, 0, 0};
    }
    return s;
}

} // namespace

int dummy_layer_count(Real h, Real dx) {
    return static_cast<int>(std::ceil(2 * h / dx - 1e-9));
}

std::vector<BoundarySample> dummy_open_box(int dimension, const Vec3& lower, const Vec3& upper,
                                           Real dx, int layers) {
    const int vertical = dimension - 1;
    std::array<int, 3> cells{1, 1, 1};
    std::array<Real, 3> step{dx, dx, dx};
    for (int d = 0; d < dimension; ++d) {
        cells[d] = sample_intervals(upper[d] - lower[d], dx);
        // Up, a spacing apart like the fluid's rows: a box 37.5 spacings high spaced its
        // floor's layers 0.987 dx apart and pushed the floor row up (perf/incompressible).
        step[d] = d == vertical ? dx : (upper[d] - lower[d]) / cells[d];
    }
    // Index ranges: [-layers, cells + layers) across, [-layers, cells) up.
    std::array<int, 3> first{0, 0, 0}, last{1, 1, 1};
    for (int d = 0; d < dimension; ++d) {
        first[d] = -layers;
        last[d] = d == vertical ? cells[d] : cells[d] + layers;
    }
    std::vector<BoundarySample> out;
    std::array<int, 3> i{};
    for (i[2] = first[2]; i[2] < last[2]; ++i[2]) {
        for (i[1] = first[1]; i[1] < last[1]; ++i[1]) {
            for (i[0] = first[0]; i[0] < last[0]; ++i[0]) {
                // Behind the box's faces by `behind` along each axis it is outside of.
                Vec3 normal{0, 0, 0}, position{0, 0, 0}, behind{0, 0, 0};
                bool outside = false;
                for (int d = 0; d < dimension; ++d) {
                    position[d] = lower[d] + (i[d] + 0.5) * step[d];
                    if (i[d] < 0) {
                        normal[d] = 1;
                        behind[d] = (-i[d] - 0.5) * step[d];
                        outside = true;
                    } else if (i[d] >= cells[d]) {
                        normal[d] = -1;
                        behind[d] = (i[d] - cells[d] + 0.5) * step[d];
                        outside = true;
                    }
                }
                if (outside) {
                    const Vec3 n = (1 / norm(normal)) * normal;
                    Real depth = 0; // to the face, or the edge or corner, along n
                    for (int d = 0; d < dimension; ++d) {
                        depth += behind[d] * std::abs(n[d]);
                    }
                    out.push_back(dummy_at(position, n, depth, dimension, dx));
                }
            }
        }
    }
    return out;
}

std::vector<BoundarySample> dummy_solid_box(const Vec3& lower, const Vec3& upper, Real dx,
                                            int layers) {
    std::array<int, 3> cells{};
    std::array<Real, 3> step{};
    for (int d = 0; d < 3; ++d) {
        cells[d] = sample_intervals(upper[d] - lower[d], dx);
        step[d] = (upper[d] - lower[d]) / cells[d];
    }
    std::vector<BoundarySample> out;
    std::array<int, 3> i{};
    for (i[2] = 0; i[2] < cells[2]; ++i[2]) {
        for (i[1] = 0; i[1] < cells[1]; ++i[1]) {
            for (i[0] = 0; i[0] < cells[0]; ++i[0]) {
                // The nearest face: its distance in cells, and its outward normal.
                int nearest = layers;
                Real behind = 0;
                Vec3 normal{0, 0, 0}, position{0, 0, 0};
                for (int d = 0; d < 3; ++d) {
                    position[d] = lower[d] + (i[d] + 0.5) * step[d];
                    for (const int side : {-1, 1}) {
                        const int depth = side < 0 ? i[d] : cells[d] - 1 - i[d];
                        if (depth < nearest) {
                            nearest = depth;
                            behind = (depth + 0.5) * step[d];
                            normal = {0, 0, 0};
                            normal[d] = side;
                        }
                    }
                }
                if (nearest < layers) {
                    out.push_back(dummy_at(position, normal, behind, 3, dx));
                }
            }
        }
    }
    return out;
}

std::vector<BoundarySample> dummy_vertical_cylinder(const Vec3& base_centre, Real radius,
                                                    Real height, Real dx, int layers) {
    const int rows = sample_intervals(height, dx);
    std::vector<BoundarySample> out;
    for (int k = 0; k < layers; ++k) {
        const Real r = radius - (k + 0.5) * dx;
        if (r <= 0) {
            break;
        }
        const long count = std::lround(2 * std::numbers::pi * r / dx);
        for (int j = 0; j < rows; ++j) {
            const Real z = base_centre[2] + (j + 0.5) * height / rows;
            if (count < 1) { // the core, on the axis
                out.push_back(
                    dummy_at({base_centre[0], base_centre[1], z}, {1, 0, 0}, radius, 3, dx));
                continue;
            }
            // Around the ring (tangent2) a dummy's patch spans its share of the surface's
            // circle, 2 R sin(pi / count): a bar a few dx across has rings of few dummies.
            const Real arc = 2 * radius * std::sin(std::numbers::pi / static_cast<Real>(count));
            for (long i = 0; i < count; ++i) {
                const Real angle = 2 * std::numbers::pi * static_cast<Real>(i) / count;
                const Vec3 normal{std::cos(angle), std::sin(angle), 0};
                BoundarySample d =
                    dummy_at({base_centre[0] + r * normal[0], base_centre[1] + r * normal[1], z},
                             normal, radius - r, 3, dx);
                d.spacing[spacing_slot(1, false)] = d.spacing[spacing_slot(1, true)] = arc;
                out.push_back(d);
            }
        }
    }
    return out;
}

std::vector<BoundarySample> dummy_segment(const Vec3& a, const Vec3& b, Real dx,
                                          const Vec3& toward_fluid, int layers) {
    const std::vector<BoundarySample> ends = sample_segment(a, b, dx, toward_fluid);
    const int cells = static_cast<int>(ends.size()) - 1;
    std::vector<BoundarySample> centres(ends.begin(), ends.end() - 1);
    for (int i = 0; i < cells; ++i) {
        centres[i].position = 0.5 * (ends[i].position + ends[i + 1].position);
    }
    return dummy_layers(centres, dx, layers);
}

std::vector<BoundarySample> dummy_cone_frustum(const Vec3& base_centre, Real bottom_radius,
                                               Real top_radius, Real height, Real dx,
                                               SurfaceFacing facing, int layers) {
    const Real widening = top_radius - bottom_radius;
    const Real slant = std::hypot(widening, height);
    const int cells = sample_intervals(slant, dx);
    // The surface normal toward the fluid, in (radial, vertical) components (as in
    // sample_cone_frustum); the layers lie along its opposite.
    const Real sign = facing == SurfaceFacing::outward ? 1 : -1;
    const Real normal_radial = sign * height / slant, normal_vertical = -sign * widening / slant;
    std::vector<BoundarySample> out;
    for (int j = 0; j < cells; ++j) {
        const Real f = (j + 0.5) / cells;
        for (int k = 0; k < layers; ++k) {
            const Real depth = (k + 0.5) * dx;
            const Real r = bottom_radius + f * widening - depth * normal_radial;
            const Real z = base_centre[2] + f * height - depth * normal_vertical;
            if (r <= 0) {
                continue;
            }
            const long count = std::max(3L, std::lround(2 * std::numbers::pi * r / dx));
            for (long i = 0; i < count; ++i) {
                const Real angle = 2 * std::numbers::pi * static_cast<Real>(i) / count;
                const Real c = std::cos(angle), s = std::sin(angle);
                out.push_back(dummy_at({base_centre[0] + r * c, base_centre[1] + r * s, z},
                                       {normal_radial * c, normal_radial * s, normal_vertical},
                                       depth, 3, dx));
            }
        }
    }
    return out;
}

std::vector<BoundarySample> dummy_annulus(const Vec3& base_centre, Real r_inner, Real r_outer,
                                          Real dx, int vertical_side, int layers) {
    const int cells = sample_intervals(r_outer - r_inner, dx);
    const Vec3 normal{0, 0, static_cast<Real>(vertical_side)};
    std::vector<BoundarySample> out;
    for (int j = 0; j < cells; ++j) {
        const Real r = r_inner + (j + 0.5) * (r_outer - r_inner) / cells;
        const long count = std::max(3L, std::lround(2 * std::numbers::pi * r / dx));
        for (int k = 0; k < layers; ++k) {
            const Real depth = (k + 0.5) * dx;
            for (long i = 0; i < count; ++i) {
                const Real angle = 2 * std::numbers::pi * static_cast<Real>(i) / count;
                out.push_back(dummy_at({base_centre[0] + r * std::cos(angle),
                                        base_centre[1] + r * std::sin(angle),
                                        base_centre[2] - depth * vertical_side},
                                       normal, depth, 3, dx));
            }
        }
    }
    return out;
}

std::vector<BoundarySample> dummy_layers(const std::vector<BoundarySample>& surface, Real dx,
                                         int layers) {
    std::vector<BoundarySample> out;
    out.reserve(surface.size() * layers);
    for (const BoundarySample& s : surface) {
        for (int k = 0; k < layers; ++k) {
            BoundarySample d = s;
            d.depth = (k + 0.5) * dx;
            d.position = s.position - d.depth * s.normal;
            out.push_back(d);
        }
    }
    return out;
}

} // namespace ecc
