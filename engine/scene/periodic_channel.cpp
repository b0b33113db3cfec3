#include "scene/periodic_channel.hpp"

#include <vector>

#include "boundary/dummy_sampling.hpp"
#include "scene/lattice_fill.hpp"

namespace ecc {

namespace {

long cells_along(Real length, Real dx) {
    return static_cast<long>(length / dx + 0.5);
}

// One plate at height z, normal +-z (the vertical, last axis) into the channel: particles at
// the lattice's cell centres (i + 1/2) dx across it.
template <int D>
std::vector<BoundarySample> plate(Real z, Real normal_z, const ChannelGeometry& c) {
    const long nx = cells_along(c.length, c.dx), ny = D == 3 ? cells_along(c.width, c.dx) : 1;
    std::vector<BoundarySample> layer;
    for (long j = 0; j < ny; ++j) {
        for (long i = 0; i < nx; ++i) {
            BoundarySample s;
            s.position = {(static_cast<Real>(i) + 0.5) * c.dx, 0, 0};
            s.normal[D - 1] = normal_z;
            s.position[D - 1] = z;
            s.tangent1 = {1, 0, 0};
            if constexpr (D == 3) {
                s.position[1] = (static_cast<Real>(j) + 0.5) * c.dx;
                s.tangent2 = {0, normal_z, 0}; // t1 x t2 = n
            }
            s.spacing.fill(D == 3 ? c.dx : 0);
            s.spacing[spacing_slot(0, false)] = c.dx;
            s.spacing[spacing_slot(0, true)] = c.dx;
            layer.push_back(s);
        }
    }
    return layer;
}

} // namespace

template <int D>
FlowScene<D> periodic_channel(const ChannelGeometry& c, const TaitEquationOfState& eos,
                              Real smoothing_length, int dummy_layers) {
    FlowScene<D> scene;
    scene.fill_bottom = 0;
    scene.fill_height = c.height;
    std::array<Real, D> lower{}, upper;
    upper[0] = cells_along(c.length, c.dx) * c.dx;
    if constexpr (D == 3) {
        upper[1] = cells_along(c.width, c.dx) * c.dx;
    }
    upper[D - 1] = c.height;
    add_lattice_fill<D>(scene.fluid, lower, upper, c.dx, c.height, eos, 0.0);
    auto wall = [&](const std::vector<BoundarySample>& surface) {
        return dummy_layers > 0 ? ecc::dummy_layers(surface, c.dx, dummy_layers) : surface;
    };
    scene.walls.add(wall(plate<D>(0, 1, c)), 0);
    scene.walls.add(wall(plate<D>(c.height, -1, c)), 1);
    scene.parts.push_back({"bottom_plate", MotionSchedule::stationary()});
    scene.parts.push_back({"top_plate", c.top_speed == 0
                                            ? MotionSchedule::stationary()
                                            : MotionSchedule::translation({c.top_speed, 0, 0}, 0)});
    const Real margin = 4 * smoothing_length;
    scene.lower = lower;
    scene.upper = upper;
    scene.lower[D - 1] = -margin;
    scene.upper[D - 1] = c.height + margin;
    scene.periodic.fill(true);
    scene.periodic[D - 1] = false;
    return scene;
}

template FlowScene<2> periodic_channel<2>(const ChannelGeometry&, const TaitEquationOfState&, Real,
                                          int);
template FlowScene<3> periodic_channel<3>(const ChannelGeometry&, const TaitEquationOfState&, Real,
                                          int);

} // namespace ecc
