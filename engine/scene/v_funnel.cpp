#include "scene/v_funnel.hpp"

#include <cmath>

#include "boundary/dummy_sampling.hpp"

namespace ecc {

namespace {

void append(std::vector<BoundarySample>& to, const std::vector<BoundarySample>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

// The side walls' surface samples (normals along x) continued past the front and back
// faces (y = -yd, yd), edge row by edge row at the walls' row spacing `step`, `rows` rows:
// extruded, they fill the wedge behind both a face and a side wall, which the faces' own
// layers (extruded along y, inside the funnel's outline) leave empty. Without it a particle
// pressed into the corner where a face meets a side wall lacks the wedge's support and
// is pushed on into it: every V-funnel run with the interface law stopped so, at
// 0.55-1.42 s (perf/validation/vfunnel-dummy-walls).
std::vector<BoundarySample> past_the_faces(const std::vector<BoundarySample>& side_walls, Real yd,
                                           Real step, int rows) {
    std::vector<BoundarySample> out;
    for (const BoundarySample& s : side_walls) {
        if (std::abs(std::abs(s.position[1]) - yd) > 1e-9) {
            continue;
        }
        const Real outward = s.position[1] > 0 ? 1 : -1;
        for (int j = 1; j <= rows; ++j) {
            BoundarySample copy = s;
            copy.position[1] += outward * j * step;
            out.push_back(copy);
        }
    }
    return out;
}

} // namespace

SceneGeometry<3> v_funnel_geometry(const VFunnel& f, Real dx) {
    const Real wo = 0.5 * f.outlet_width, wt = 0.5 * f.top_width, yd = 0.5 * f.depth;
    const Real z_lid = f.lid_z(), z_neck = f.neck_z(), z_top = f.top_z();
    SceneGeometry<3> g;

    PartSamples funnel{"funnel", MotionSchedule::stationary(), {}};
    for (const Real y : {-yd, yd}) { // front and back faces, the fluid between them
        append(funnel.samples, sample_planar_polygon({{-wo, y, z_lid},
                                                      {wo, y, z_lid},
                                                      {wo, y, z_neck},
                                                      {wt, y, z_top},
                                                      {-wt, y, z_top},
                                                      {-wo, y, z_neck}},
                                                     dx, {0, -y, 0}));
    }
    std::vector<BoundarySample> side_walls;
    for (const Real side : {-1.0, 1.0}) { // tapering walls and outlet walls, fluid toward x = 0
        append(side_walls,
               sample_rectangle({side * wo, -yd, z_neck}, {side * (wt - wo), 0, f.taper_height},
                                {0, f.depth, 0}, dx, {-side, 0, 0}));
        append(side_walls,
               sample_axis_aligned_rectangle(0, side > 0 ? -1 : 1, {side * wo, -yd, z_lid},
                                             {side * wo, yd, z_neck}, dx));
    }
    append(funnel.samples, side_walls);
    funnel.dummies = [=, own = funnel.samples](int layers) {
        const Real step = f.depth / sample_intervals(f.depth, dx); // the side walls' rows
        const int rows = static_cast<int>(std::ceil(layers * dx / step - 1e-9));
        std::vector<BoundarySample> surface = own;
        append(surface, past_the_faces(side_walls, yd, step, rows));
        return dummy_layers(surface, dx, layers);
    };
    PartSamples lid{"lid", f.lid.schedule({0, 0, -1}, 4 * dx),
                    sample_axis_aligned_rectangle(2, 1, {-wo, -yd, z_lid}, {wo, yd, z_lid}, dx)};
    const Real cl = 0.5 * f.container_length, cw = 0.5 * f.container_width;
    PartSamples container{
        "container", MotionSchedule::stationary(),
        sample_open_box_3d({-cl, -cw, 0}, {cl, cw, f.container_height}, dx), [=](int layers) {
            return dummy_open_box(3, {-cl, -cw, 0}, {cl, cw, f.container_height}, dx, layers);
        }};
    g.parts = {std::move(funnel), std::move(lid), std::move(container)};

    const auto across_x = centred_cells(-wt, wt, dx);
    const auto across_y = centred_cells(-yd, yd, dx);
    g.fill.lower = {across_x[0], across_y[0], z_lid};
    g.fill.upper = {across_x[1], across_y[1], z_lid + lattice_height(z_top - z_lid, dx)};
    const Real inset = 0.5 * dx * (1 - 1e-9);
    g.fill.inside = [=](const std::array<Real, 3>& x) {
        const Real z = x[2], r = std::abs(x[0]);
        if (std::abs(x[1]) > yd - inset || z < z_lid + inset) {
            return false;
        }
        if (z <= z_neck) {
            return r <= wo - inset;
        }
        const Real half_width = wo + (wt - wo) * (z - z_neck) / f.taper_height;
        return half_width - r >= inset;
    };
    g.fill_bottom = z_lid;
    g.fill_top = g.fill.upper[2];
    return g;
}

} // namespace ecc
