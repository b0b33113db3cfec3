#pragma once
// The V-funnel discharge (cases.md, "V-funnel"): the share of the fill still above the
// outlet plane, and the speed of the material in the outlet section.
#include <array>

#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

// The mass of the mortar and fibre particles above z = plane (strictly) over their total
// mass (0 with no particles). The discharged fraction is 1 minus it.
template <int D>
Real fraction_above(const Particles& p, Real plane);

// The mean downward speed (-v_z) of the mortar and fibre particles inside the box
// [lower, upper] (the outlet section), 0 when it holds none, m/s.
Real mean_downward_speed(const Particles& p, const std::array<Real, 3>& lower,
                         const std::array<Real, 3>& upper);

} // namespace ecc
