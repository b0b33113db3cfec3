#include "scene/funnel_mould.hpp"

#include <cmath>

#include "boundary/dummy_sampling.hpp"

namespace ecc {

namespace {

void append(std::vector<BoundarySample>& to, const std::vector<BoundarySample>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

} // namespace

analysis::SpecimenBox FunnelMould::specimen(Real width) const {
    analysis::SpecimenBox box;
    box.lo = {0, 0, 0};
    box.hi = {mould_length, width, mould_depth};
    return box;
}

template <int D>
SceneGeometry<D> funnel_mould_geometry(const FunnelMould& c, Real dx) {
    const Real x0 = c.funnel_lower_x(), x1 = x0 + c.funnel_length;
    const Real lid = c.lid_height, fill_top = lid + lattice_height(c.fill_height, dx);
    const Real funnel_top = fill_top + 4 * dx;
    SceneGeometry<D> g;
    PartSamples mould{"mould", MotionSchedule::stationary(), {}};
    PartSamples funnel{"funnel", MotionSchedule::stationary(), {}};
    Vec3 down{};
    down[D - 1] = -1;
    PartSamples lid_part{"lid", c.lid.schedule(down, 4 * dx), {}};
    if constexpr (D == 2) {
        mould.samples = sample_open_box_2d({0, 0, 0}, {c.mould_length, lid, 0}, dx);
        mould.dummies = [=](int layers) {
            return dummy_open_box(2, {0, 0, 0}, {c.mould_length, lid, 0}, dx, layers);
        };
        append(funnel.samples, sample_segment({x0, lid, 0}, {x0, funnel_top, 0}, dx, {1, 0, 0}));
        append(funnel.samples, sample_segment({x1, lid, 0}, {x1, funnel_top, 0}, dx, {-1, 0, 0}));
        lid_part.samples = sample_segment({x0, lid, 0}, {x1, lid, 0}, dx, {0, 1, 0});
    } else {
        const Real y0 = 0.5 * (c.mould_width - c.funnel_width), y1 = y0 + c.funnel_width;
        mould.samples = sample_open_box_3d({0, 0, 0}, {c.mould_length, c.mould_width, lid}, dx);
        mould.dummies = [=](int layers) {
            return dummy_open_box(3, {0, 0, 0}, {c.mould_length, c.mould_width, lid}, dx, layers);
        };
        append(funnel.samples,
               sample_axis_aligned_rectangle(0, 1, {x0, y0, lid}, {x0, y1, funnel_top}, dx));
        append(funnel.samples,
               sample_axis_aligned_rectangle(0, -1, {x1, y0, lid}, {x1, y1, funnel_top}, dx));
        append(funnel.samples,
               sample_axis_aligned_rectangle(1, 1, {x0, y0, lid}, {x1, y0, funnel_top}, dx));
        append(funnel.samples,
               sample_axis_aligned_rectangle(1, -1, {x0, y1, lid}, {x1, y1, funnel_top}, dx));
        lid_part.samples = sample_axis_aligned_rectangle(2, 1, {x0, y0, lid}, {x1, y1, lid}, dx);
        const auto across_y = centred_cells(y0, y1, dx);
        g.fill.lower[1] = across_y[0];
        g.fill.upper[1] = across_y[1];
    }
    g.parts = {std::move(mould), std::move(funnel), std::move(lid_part)};
    const auto across_x = centred_cells(x0, x1, dx);
    g.fill.lower[0] = across_x[0];
    g.fill.upper[0] = across_x[1];
    g.fill.lower[D - 1] = lid;
    g.fill.upper[D - 1] = fill_top;
    g.fill_bottom = lid;
    g.fill_top = fill_top;
    return g;
}

template SceneGeometry<2> funnel_mould_geometry<2>(const FunnelMould&, Real);
template SceneGeometry<3> funnel_mould_geometry<3>(const FunnelMould&, Real);

} // namespace ecc
