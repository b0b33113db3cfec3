#pragma once
// Straight fibre chains alone (no fluid), for the link tests: the default link rest length,
// a 3D mortar particle's mass, the default fibre's EA, and link lengths.
#include <array>
#include <cmath>

#include "fibre_test_support.hpp"
#include "particles/particles.hpp"

namespace ecc::testing {

inline constexpr Real link_rest_length = 0.002;                            // r0_f [m]
inline constexpr Real mortar_particle_mass = 2065 * 0.004 * 0.004 * 0.004; // 3D, dx = 4 mm [kg]

inline Real default_axial_stiffness() {
    return fibre_parameters(3).axial_stiffness();
}

// A straight chain of n particles `spacing` apart along the unit vector `axis`, linked with
// rest length r0_f.
inline Particles straight_chain(int n, Real spacing, const std::array<Real, 3>& axis,
                                Real mass = mortar_particle_mass) {
    Particles p(3);
    for (int k = 0; k < n; ++k) {
        const std::array<Real, 3> x{0.01 + k * spacing * axis[0], 0.02 + k * spacing * axis[1],
                                    0.03 + k * spacing * axis[2]};
        const auto a = p.add(Kind::fibre, x, 2065, mass, 0);
        if (k > 0) {
            p.links.add(a - 1, a, link_rest_length);
        }
    }
    return p;
}

inline Real link_length(const Particles& p, const FibreLink& l) {
    Real r2 = 0;
    for (int d = 0; d < 3; ++d) {
        r2 += (p.x[d][l.j] - p.x[d][l.i]) * (p.x[d][l.j] - p.x[d][l.i]);
    }
    return std::sqrt(r2);
}

} // namespace ecc::testing
