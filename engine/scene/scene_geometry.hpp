#pragma once
// What a geometry builder of a workability test or casting returns (cases.md): the boundary
// samples of each named part with its prescribed motion (model.md section 4, "Moving
// boundaries"), and the region the fill occupies. The fill region doubles as the region
// the fibres are drawn in (model.md section 5), and its box is the lattice box: the
// builders choose it so that the lattice cells line up with the container's walls.
//
// Vectors are in the case's axes: 2D (x, z) in components 0 and 1, the vertical axis last.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "boundary/motion.hpp"
#include "boundary/wall_sampling.hpp"
#include "fibres/fibre_generation.hpp"

namespace ecc {

// A part's wetted surface, and how its dummy walls are made (boundary/dummy_sampling.hpp):
// by `dummies(layers)` where the builder knows the solid (an open box's shell, the bars'
// rings), else by extruding the surface samples.
struct PartSamples {
    std::string name;
    MotionSchedule motion = MotionSchedule::stationary();
    std::vector<BoundarySample> samples;
    std::function<std::vector<BoundarySample>(int layers)> dummies{};
    bool seen_from_every_side = false; // BoundaryPart::seen_from_every_side
};

template <int D>
struct SceneGeometry {
    std::vector<PartSamples> parts;
    FibreFillRegion<D> fill; // lattice box and the points of it inside the fill
    Real fill_bottom = 0;    // the vertical coordinate the fill stands on, m
    Real fill_top = 0;       // the top of the fill (its free surface), m

    const PartSamples* find(const std::string& name) const {
        const auto it = std::find_if(parts.begin(), parts.end(),
                                     [&](const PartSamples& p) { return p.name == name; });
        return it == parts.end() ? nullptr : &*it;
    }
};

// How a lid or gate is taken away at `time`: instantly (speed 0), or moved at `speed` along
// `direction` (a unit vector away from the fill) over `clearance` metres and then removed.
struct PartRelease {
    Real time = 0;
    Real speed = 0; // m/s; 0: instant removal
    MotionSchedule schedule(const Vec3& direction, Real clearance) const {
        if (speed == 0) {
            return MotionSchedule::removal(time);
        }
        return MotionSchedule::lift_then_removal(speed * direction, time, clearance);
    }
};

// The lattice box along one axis that holds a whole number of cells of `dx` centred in
// [lo, hi] (so the first and last particles are equally far from walls at lo and hi).
inline std::array<Real, 2> centred_cells(Real lo, Real hi, Real dx) {
    const Real cells = std::floor((hi - lo) / dx + 1e-9);
    const Real margin = 0.5 * ((hi - lo) - cells * dx);
    return {lo + margin, hi - margin};
}

// The height of the lattice rows that fill to `height` at spacing dx: the whole number of
// rows nearest to height / dx (at least one), so that the fill's volume is the nearest the
// lattice can make; the top row's centre is never above `height`.
inline Real lattice_height(Real height, Real dx) {
    return std::max(Real{1}, std::floor(height / dx + 0.5 + 1e-9)) * dx; // halves round up
}

} // namespace ecc
