#include "scene/periodic_channel.hpp"

#include <vector>

#include "boundary/dummy_sampling.hpp"
#include "scene/lattice_fill.hpp"

namespace ecc {

namespace {

// One plate: particles at x = (i + 1/2) dx, i < L/dx, normal +-z into the channel.
std::vector<BoundarySample> plate(Real z, Real normal_z, const ChannelGeometry& c, long columns) {
    std::vector<BoundarySample> row;
    for (long i = 0; i < columns; ++i) {
        BoundarySample s;
        s.position = {(static_cast<Real>(i) + 0.5) * c.dx, z, 0};
        s.normal = {0, normal_z, 0};
        s.tangent1 = {1, 0, 0};
        s.spacing[spacing_slot(0, false)] = c.dx;
        s.spacing[spacing_slot(0, true)] = c.dx;
        row.push_back(s);
    }
    return row;
}

} // namespace

FlowScene<2> periodic_channel_2d(const ChannelGeometry& c, const TaitEquationOfState& eos,
                                 Real smoothing_length, int dummy_layers) {
    FlowScene<2> scene;
    scene.fill_bottom = 0;
    scene.fill_height = c.height;
    add_lattice_fill<2>(scene.fluid, {0, 0}, {c.length, c.height}, c.dx, c.height, eos, 0.0);
    const long columns = static_cast<long>(c.length / c.dx + 0.5);
    auto wall = [&](const std::vector<BoundarySample>& surface) {
        return dummy_layers > 0 ? ecc::dummy_layers(surface, c.dx, dummy_layers) : surface;
    };
    scene.walls.add(wall(plate(0, 1, c, columns)), 0);
    scene.walls.add(wall(plate(c.height, -1, c, columns)), 1);
    scene.parts.push_back({"bottom_plate", MotionSchedule::stationary()});
    scene.parts.push_back({"top_plate", c.top_speed == 0
                                            ? MotionSchedule::stationary()
                                            : MotionSchedule::translation({c.top_speed, 0, 0}, 0)});
    const Real margin = 4 * smoothing_length;
    scene.lower = {0, -margin};
    scene.upper = {columns * c.dx, c.height + margin};
    scene.periodic = {true, false};
    return scene;
}

} // namespace ecc
