#include "boundary/wall_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ecc {

namespace {

Vec3 unit(const Vec3& a) {
    return (1 / norm(a)) * a;
}

// The unit normal candidate flipped to the fluid side of `toward_fluid`.
Vec3 orient_toward(const Vec3& unit_normal, const Vec3& toward_fluid) {
    const Real side = dot(unit_normal, toward_fluid);
    if (!(std::abs(side) > 1e-12 * norm(toward_fluid))) {
        throw std::invalid_argument("wall sampling: toward_fluid lies in the wall");
    }
    return side > 0 ? unit_normal : -1 * unit_normal;
}

void append(std::vector<BoundarySample>& to, const std::vector<BoundarySample>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

} // namespace

int sample_intervals(Real length, Real spacing) {
    if (!(length > 0) || !(spacing > 0)) {
        throw std::invalid_argument("wall sampling: length and spacing must be positive");
    }
    return std::max(1, static_cast<int>(std::lround(length / spacing)));
}

std::vector<BoundarySample> sample_segment(const Vec3& a, const Vec3& b, Real spacing,
                                           const Vec3& toward_fluid) {
    const Vec3 along{b[0] - a[0], b[1] - a[1], 0};
    const Real length = norm(along);
    const int n = sample_intervals(length, spacing);
    const Real step = length / n;
    const Vec3 tangent = unit(along);
    const Vec3 normal = orient_toward({-tangent[1], tangent[0], 0}, toward_fluid);

    std::vector<BoundarySample> samples(n + 1);
    for (int i = 0; i <= n; ++i) {
        BoundarySample& s = samples[i];
        const Real f = static_cast<Real>(i) / n;
        s.position = {a[0] + f * along[0], a[1] + f * along[1], 0};
        s.normal = normal;
        s.tangent1 = tangent;
        s.spacing = {step, step, 0, 0};
    }
    return samples;
}

std::vector<BoundarySample> sample_rectangle(const Vec3& origin, const Vec3& edge1,
                                             const Vec3& edge2, Real spacing,
                                             const Vec3& toward_fluid) {
    const Real length1 = norm(edge1);
    const Real length2 = norm(edge2);
    if (std::abs(dot(edge1, edge2)) > 1e-9 * length1 * length2) {
        throw std::invalid_argument("sample_rectangle: the edges must be perpendicular");
    }
    const int n1 = sample_intervals(length1, spacing);
    const int n2 = sample_intervals(length2, spacing);
    const Vec3 normal = orient_toward(unit(cross(edge1, edge2)), toward_fluid);
    const Vec3 t1 = unit(edge1);
    const Vec3 t2 = unit(edge2);
    const Real step1 = length1 / n1;
    const Real step2 = length2 / n2;

    std::vector<BoundarySample> samples;
    samples.reserve(static_cast<std::size_t>(n1 + 1) * (n2 + 1));
    for (int j = 0; j <= n2; ++j) {
        for (int i = 0; i <= n1; ++i) {
            BoundarySample s;
            s.position =
                origin + (static_cast<Real>(i) / n1) * edge1 + (static_cast<Real>(j) / n2) * edge2;
            s.normal = normal;
            s.tangent1 = t1;
            s.tangent2 = t2;
            s.spacing = {step1, step1, step2, step2};
            samples.push_back(s);
        }
    }
    return samples;
}

std::vector<BoundarySample> sample_axis_aligned_rectangle(int normal_axis, int fluid_side,
                                                          const Vec3& lower, const Vec3& upper,
                                                          Real spacing) {
    if (normal_axis < 0 || normal_axis > 2 || (fluid_side != 1 && fluid_side != -1)) {
        throw std::invalid_argument("sample_axis_aligned_rectangle: bad axis or side");
    }
    if (lower[normal_axis] != upper[normal_axis]) {
        throw std::invalid_argument(
            "sample_axis_aligned_rectangle: the corners must lie in one axis plane");
    }
    const int a1 = (normal_axis + 1) % 3;
    const int a2 = (normal_axis + 2) % 3;
    Vec3 edge1{}, edge2{}, toward{};
    edge1[a1] = upper[a1] - lower[a1];
    edge2[a2] = upper[a2] - lower[a2];
    toward[normal_axis] = fluid_side;
    return sample_rectangle(lower, edge1, edge2, spacing, toward);
}

std::vector<BoundarySample> sample_cone_frustum(const Vec3& base_centre, Real bottom_radius,
                                                Real top_radius, Real height, Real spacing,
                                                SurfaceFacing facing) {
    if (!(bottom_radius > 0) || !(top_radius > 0)) {
        throw std::invalid_argument("sample_cone_frustum: radii must be positive");
    }
    const Real widening = top_radius - bottom_radius;
    const Real slant = std::hypot(widening, height);
    const int rings = sample_intervals(slant, spacing);
    // Outward surface normal (height e_r - widening e_z)/slant; t2 = (widening e_r + height
    // e_z)/slant: the gradient of sqrt(x^2 + y^2) - R(z) and the slant direction.
    const Real sign = facing == SurfaceFacing::outward ? 1 : -1;
    const Real normal_radial = sign * height / slant;
    const Real normal_vertical = -sign * widening / slant;

    std::vector<BoundarySample> samples;
    for (int j = 0; j <= rings; ++j) {
        const Real f = static_cast<Real>(j) / rings;
        const Real radius = bottom_radius + f * widening;
        const Real z = base_centre[2] + f * height;
        const int count =
            std::max(3, static_cast<int>(std::lround(2 * std::numbers::pi * radius / spacing)));
        const Real arc = 2 * std::numbers::pi * radius / count;
        for (int i = 0; i < count; ++i) {
            const Real angle = 2 * std::numbers::pi * i / count;
            const Real c = std::cos(angle);
            const Real s = std::sin(angle);
            BoundarySample b;
            b.position = {base_centre[0] + radius * c, base_centre[1] + radius * s, z};
            b.normal = {normal_radial * c, normal_radial * s, normal_vertical};
            b.tangent1 = {-s, c, 0};
            b.tangent2 = {widening / slant * c, widening / slant * s, height / slant};
            b.spacing = {arc, arc, slant / rings, slant / rings};
            samples.push_back(b);
        }
    }
    return samples;
}

std::vector<BoundarySample> sample_vertical_cylinder(const Vec3& base_centre, Real radius,
                                                     Real height, Real spacing,
                                                     SurfaceFacing facing) {
    return sample_cone_frustum(base_centre, radius, radius, height, spacing, facing);
}

std::vector<BoundarySample> sample_planar_polygon(const std::vector<Vec3>& vertices, Real spacing,
                                                  const Vec3& toward_fluid) {
    if (vertices.size() < 3) {
        throw std::invalid_argument("sample_planar_polygon: needs at least three vertices");
    }
    const Vec3& origin = vertices[0];
    Vec3 area{}; // twice the vector area (a sum of fan triangles): the plane's normal
    for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
        area = area + cross(vertices[i] - origin, vertices[i + 1] - origin);
    }
    const Vec3 plane_normal = unit(area);
    const Vec3 t1 = unit(vertices[1] - origin);
    const Vec3 t2 = cross(plane_normal, t1);
    const Real scale = norm(vertices[1] - origin);
    std::vector<std::array<Real, 2>> outline; // (s, u) along (t1, t2)
    for (const Vec3& v : vertices) {
        if (std::abs(dot(v - origin, plane_normal)) > 1e-9 * scale) {
            throw std::invalid_argument("sample_planar_polygon: the vertices are not coplanar");
        }
        outline.push_back({dot(v - origin, t1), dot(v - origin, t2)});
    }
    const auto [u_low, u_high] = std::minmax_element(
        outline.begin(), outline.end(), [](const auto& a, const auto& b) { return a[1] < b[1]; });
    const Real u_min = (*u_low)[1], u_max = (*u_high)[1];
    const int rows = sample_intervals(u_max - u_min, spacing);
    const Real row_step = (u_max - u_min) / rows;
    const Vec3 normal = orient_toward(plane_normal, toward_fluid);

    std::vector<BoundarySample> samples;
    for (int j = 0; j <= rows; ++j) {
        const Real u = j == rows ? u_max : u_min + j * row_step;
        Real s_min = std::numeric_limits<Real>::infinity(), s_max = -s_min;
        for (std::size_t i = 0; i < outline.size(); ++i) {
            const auto& a = outline[i];
            const auto& b = outline[(i + 1) % outline.size()];
            const Real tolerance = 1e-12 * scale;
            if (u < std::min(a[1], b[1]) - tolerance || u > std::max(a[1], b[1]) + tolerance) {
                continue;
            }
            if (std::abs(b[1] - a[1]) <= tolerance) { // an edge along this row
                s_min = std::min({s_min, a[0], b[0]});
                s_max = std::max({s_max, a[0], b[0]});
                continue;
            }
            const Real f = std::clamp((u - a[1]) / (b[1] - a[1]), Real{0}, Real{1});
            const Real s = a[0] + f * (b[0] - a[0]);
            s_min = std::min(s_min, s);
            s_max = std::max(s_max, s);
        }
        const Real chord = s_max - s_min;
        const int n = chord > 1e-12 * scale ? sample_intervals(chord, spacing) : 0;
        const Real step = n > 0 ? chord / n : spacing;
        for (int i = 0; i <= n; ++i) {
            BoundarySample b;
            const Real s = n > 0 ? s_min + chord * i / n : s_min;
            b.position = origin + s * t1 + u * t2;
            b.normal = normal;
            b.tangent1 = t1;
            b.tangent2 = t2;
            b.spacing = {step, step, row_step, row_step};
            samples.push_back(b);
        }
    }
    return samples;
}

std::vector<BoundarySample> sample_open_box_2d(const Vec3& lower, const Vec3& upper, Real spacing) {
    const Vec3 floor_right{upper[0], lower[1], 0};
    const Vec3 top_left{lower[0], upper[1], 0};
    std::vector<BoundarySample> samples = sample_segment(lower, floor_right, spacing, {0, 1, 0});
    append(samples, sample_segment(lower, top_left, spacing, {1, 0, 0}));
    append(samples, sample_segment(floor_right, {upper[0], upper[1], 0}, spacing, {-1, 0, 0}));
    return samples;
}

std::vector<BoundarySample> sample_open_box_3d(const Vec3& lower, const Vec3& upper, Real spacing) {
    const Vec3 ex{upper[0] - lower[0], 0, 0};
    const Vec3 ey{0, upper[1] - lower[1], 0};
    const Vec3 ez{0, 0, upper[2] - lower[2]};
    std::vector<BoundarySample> samples = sample_rectangle(lower, ex, ey, spacing, {0, 0, 1});
    append(samples, sample_rectangle(lower, ey, ez, spacing, {1, 0, 0}));
    append(samples, sample_rectangle(lower + ex, ey, ez, spacing, {-1, 0, 0}));
    append(samples, sample_rectangle(lower, ex, ez, spacing, {0, 1, 0}));
    append(samples, sample_rectangle(lower + ey, ex, ez, spacing, {0, -1, 0}));
    return samples;
}

} // namespace ecc
