#include "scene/u_box.hpp"

#include <cmath>

#include "boundary/dummy_sampling.hpp"

namespace ecc {

namespace {

void append(std::vector<BoundarySample>& to, const std::vector<BoundarySample>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

} // namespace

std::vector<std::array<Real, 2>> UBox::bar_centres() const {
    std::vector<std::array<Real, 2>> centres;
    for (int k = 0; k < bar_count; ++k) {
        centres.push_back({chamber_length + 0.5 * partition,
                           0.5 * width + (k - 0.5 * (bar_count - 1)) * bar_spacing});
    }
    return centres;
}

SceneGeometry<3> u_box_geometry(const UBox& u, Real dx) {
    const Real l = u.chamber_length, t = u.partition, w = u.width, opening = u.opening_height;
    SceneGeometry<3> g;
    PartSamples box{"box", MotionSchedule::stationary(),
                    sample_open_box_3d({0, 0, 0}, {2 * l + t, w, u.height}, dx), [=](int layers) {
                        return dummy_open_box(3, {0, 0, 0}, {2 * l + t, w, u.height}, dx, layers);
                    }};
    PartSamples partition{"partition", MotionSchedule::stationary(), {}};
    append(partition.samples,
           sample_axis_aligned_rectangle(0, -1, {l, 0, opening}, {l, w, u.height}, dx));
    append(partition.samples,
           sample_axis_aligned_rectangle(0, 1, {l + t, 0, opening}, {l + t, w, u.height}, dx));
    append(partition.samples,
           sample_axis_aligned_rectangle(2, -1, {l, 0, opening}, {l + t, w, opening}, dx));
    PartSamples gate{"gate", u.gate.schedule({0, 0, 1}, opening),
                     sample_axis_aligned_rectangle(0, -1, {l, 0, 0}, {l, w, opening}, dx)};
    g.parts = {std::move(box), std::move(partition), std::move(gate)};
    if (u.bar_count > 0) {
        PartSamples bars{"bars", MotionSchedule::stationary(), {}};
        bars.seen_from_every_side = true; // solid, 3.25 dx across at the default dx
        const Real radius = 0.5 * u.bar_diameter;
        for (const auto& c : u.bar_centres()) {
            append(bars.samples, sample_vertical_cylinder({c[0], c[1], 0}, radius, opening, dx,
                                                          SurfaceFacing::outward));
        }
        bars.dummies = [=, centres = u.bar_centres()](int layers) {
            std::vector<BoundarySample> out;
            for (const auto& c : centres) {
                append(out, dummy_vertical_cylinder({c[0], c[1], 0}, radius, opening, dx, layers));
            }
            return out;
        };
        g.parts.push_back(std::move(bars));
    }

    const auto across_x = centred_cells(0, l, dx);
    const auto across_y = centred_cells(0, w, dx);
    g.fill.lower = {across_x[0], across_y[0], 0};
    g.fill.upper = {across_x[1], across_y[1], lattice_height(u.fill_height, dx)};
    // The bars (13 mm) are thicker than the partition (10 mm): they reach past the gate's
    // plane into chamber 1, and the fill keeps dx/2 from their surface too.
    const auto centres = u.bar_centres();
    const Real clear = 0.5 * u.bar_diameter + 0.5 * dx * (1 - 1e-9);
    g.fill.inside = [centres, clear](const std::array<Real, 3>& x) {
        for (const auto& c : centres) {
            if (std::hypot(x[0] - c[0], x[1] - c[1]) < clear) {
                return false;
            }
        }
        return true;
    };
    g.fill_bottom = 0;
    g.fill_top = g.fill.upper[2];
    return g;
}

} // namespace ecc
