#include "scene/slump_cone.hpp"

#include <cmath>

#include "boundary/dummy_sampling.hpp"

namespace ecc {

namespace {

// With dummy walls the cone is a sheet 1.5 dx thick (walls.md section 1: a thin solid wetted
// on both faces), its inner face, its outer face and its rim each with their own layers:
// once lifted, the material flows out under the rim and can meet the outer face. The
// fluid on one face must stay further behind the other face than the face margin and the
// crossed-wall check's reach (dx / 2 and dx: solver/stability_check.hpp) even when pressed
// onto its own face, so the sheet is thicker than dx (a steel cone's is 1-2 mm). The sheet's
// horizontal width is its thickness / cos(slope), so that both faces meet the plate.
Real cone_sheet_width(Real bottom, Real top, Real h, Real dx) {
    return 1.5 * dx * std::hypot(bottom - top, h) / h;
}

std::vector<BoundarySample> cone_sheet_dummies_2d(Real bottom, Real top, Real h, Real dx,
                                                  int layers) {
    const Real across = cone_sheet_width(bottom, top, h, dx);
    std::vector<BoundarySample> out;
    for (const Real side : {-1.0, 1.0}) { // the left and the right wall
        const auto append = [&](const std::vector<BoundarySample>& more) {
            out.insert(out.end(), more.begin(), more.end());
        };
        const Vec3 inward{-side, 0, 0};
        append(dummy_segment({side * bottom, 0, 0}, {side * top, h, 0}, dx, inward, layers));
        append(dummy_segment({side * (bottom + across), 0, 0}, {side * (top + across), h, 0}, dx,
                             -1 * inward, layers));
        append(dummy_segment({side * bottom, 0, 0}, {side * (bottom + across), 0, 0}, dx,
                             {0, -1, 0}, layers));
    }
    return out;
}

std::vector<BoundarySample> cone_sheet_dummies_3d(Real bottom, Real top, Real h, Real dx,
                                                  int layers) {
    const Real across = cone_sheet_width(bottom, top, h, dx);
    auto out = dummy_cone_frustum({0, 0, 0}, bottom, top, h, dx, SurfaceFacing::inward, layers);
    const auto outer = dummy_cone_frustum({0, 0, 0}, bottom + across, top + across, h, dx,
                                          SurfaceFacing::outward, layers);
    const auto rim = dummy_annulus({0, 0, 0}, bottom, bottom + across, dx, -1, layers);
    out.insert(out.end(), outer.begin(), outer.end());
    out.insert(out.end(), rim.begin(), rim.end());
    return out;
}

} // namespace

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
        cone.dummies = [=](int layers) {
            return cone_sheet_dummies_2d(bottom, top, h, dx, layers);
        };
    } else {
        plate.samples = sample_rectangle({-half_plate, -half_plate, 0}, {c.plate_width, 0, 0},
                                         {0, c.plate_width, 0}, dx, {0, 0, 1});
        cone.samples = sample_cone_frustum({0, 0, 0}, bottom, top, h, dx, SurfaceFacing::inward);
        cone.dummies = [=](int layers) {
            return cone_sheet_dummies_3d(bottom, top, h, dx, layers);
        };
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
