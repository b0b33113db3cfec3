#include "scene/slump_cone.hpp"

#include <cmath>

namespace ecc {

template <int D>
SceneGeometry<D> slump_cone_geometry(const SlumpCone& c, Real dx) {
    const Real bottom = 0.5 * c.bottom_diameter, top = 0.5 * c.top_diameter, h = c.height;
    const Real half_plate = 0.5 * c.plate_width;
    SceneGeometry<D> g;
    PartSamples plate{"plate", MotionSchedule::stationary(), {}};
    Vec3 up{};
    up[D - 1] = 1;
    PartSamples cone{
        "cone", MotionSchedule::lift_then_removal(c.lift_speed * up, 0, c.lift_clearance), {}};
    if constexpr (D == 2) {
        plate.samples = sample_segment({-half_plate, 0, 0}, {half_plate, 0, 0}, dx, {0, 1, 0});
        cone.samples = sample_segment({-bottom, 0, 0}, {-top, h, 0}, dx, {1, 0, 0});
        const auto right = sample_segment({bottom, 0, 0}, {top, h, 0}, dx, {-1, 0, 0});
        cone.samples.insert(cone.samples.end(), right.begin(), right.end());
    } else {
        plate.samples = sample_rectangle({-half_plate, -half_plate, 0}, {c.plate_width, 0, 0},
                                         {0, c.plate_width, 0}, dx, {0, 0, 1});
        cone.samples = sample_cone_frustum({0, 0, 0}, bottom, top, h, dx, SurfaceFacing::inward);
    }
    g.parts = {std::move(plate), std::move(cone)};

    const auto across = centred_cells(-bottom, bottom, dx);
    for (int d = 0; d < D - 1; ++d) {
        g.fill.lower[d] = across[0];
        g.fill.upper[d] = across[1];
    }
    g.fill.lower[D - 1] = 0;
    g.fill.upper[D - 1] = lattice_height(h, dx);
    g.fill.inside = [=](const std::array<Real, D>& x) {
        Real r2 = 0;
        for (int d = 0; d < D - 1; ++d) {
            r2 += x[d] * x[d];
        }
        const Real z = x[D - 1];
        const Real radius = bottom + (top - bottom) * z / h;
        return radius - std::sqrt(r2) >= 0.5 * dx * (1 - 1e-9) && z >= 0.5 * dx;
    };
    g.fill_bottom = 0;
    g.fill_top = g.fill.upper[D - 1];
    return g;
}

template SceneGeometry<2> slump_cone_geometry<2>(const SlumpCone&, Real);
template SceneGeometry<3> slump_cone_geometry<3>(const SlumpCone&, Real);

} // namespace ecc
