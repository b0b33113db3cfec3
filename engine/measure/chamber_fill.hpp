#pragma once
// The U-box measures (cases.md, "U-box"; 3D): the mean free-surface height of the material
// in a chamber, and where the fibres went.
#include <array>
#include <cstddef>
#include <vector>

#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

// The material's volume in the chamber, sum m_a / rho_a over the mortar and fibre
// particles whose (x, y) lies in the footprint [lower, upper], divided by the footprint's
// area: its mean free-surface height above the floor, m (the height a level surface would
// have).
Real mean_fill_height(const Particles& p, const std::array<Real, 2>& lower,
                      const std::array<Real, 2>& upper);

// The fibres whose centroid (the mean of their particles' positions) has x >= x_from: the
// fibres that passed into chamber 2.
std::size_t fibres_beyond(const Particles& p, Real x_from);

// The fibres held at the bars: those with a particle within `reach` of a bar's surface,
// i.e. closer than radius + reach to a bar's axis (horizontal distance) and below
// bar_top. The cases use reach = the fibre's link rest length r0_f (the fibre touches or
// wraps the bar within one link).
std::size_t fibres_at_bars(const Particles& p, const std::vector<std::array<Real, 2>>& centres,
                           Real radius, Real bar_top, Real reach);

} // namespace ecc
