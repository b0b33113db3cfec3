#pragma once
// The exact steady profile of the Cross law (model.md section 2) in a body-force-driven
// channel, the reference the bingham-poiseuille-2d case is held to alongside the ideal
// Bingham solution (its regularisation at mu_0 = 1000 mu_B is 1.2 % off Bingham, L2, at
// the case's defaults; scripts/cross_channel_reference.py prints both).
//
// Plates at z = 0 and z = H, driven by g_x: the shear stress is tau(y) = rho g_x y with
// y = |z - H/2| (force balance on the slab |z - H/2| < y). The Cross stress
// tau = mu_eff(gdot) gdot, mu_eff = (mu_0 + K mu_B gdot)/(1 + K gdot), K = mu_0/tau_B,
// is inverted for gdot >= 0, the positive root of
//     K mu_B gdot^2 + (mu_0 - K tau) gdot - tau = 0,
// and integrated from the no-slip wall: u(y) = int_y^{H/2} gdot(rho g_x s) ds.
#include <cmath>

#include "core/real.hpp"

namespace ecc {

struct CrossChannel {
    Real density = 0;              // rho, kg/m^3
    Real plastic_viscosity = 0;    // mu_B, Pa s
    Real yield_stress = 0;         // tau_B, Pa
    Real zero_shear_viscosity = 0; // mu_0, Pa s
    Real acceleration = 0;         // g_x, m/s^2
    Real height = 0;               // H, m
};

// The Cross law's shear rate at shear stress tau >= 0 (the quadratic's positive root,
// written without cancellation for either sign of its linear coefficient).
inline Real cross_shear_rate(const CrossChannel& c, Real tau) {
    const Real k = c.zero_shear_viscosity / c.yield_stress;
    const Real a = k * c.plastic_viscosity, b = c.zero_shear_viscosity - k * tau;
    const Real root = std::sqrt(b * b + 4 * a * tau);
    return b < 0 ? (root - b) / (2 * a) : 2 * tau / (b + root);
}

// u(z) of the Cross law, composite Simpson's rule with `intervals` (even) panels from
// y to the wall; the integrand is smooth (analytic in tau), so 400 panels give ~1e-10.
inline Real cross_channel_velocity(const CrossChannel& c, Real z, int intervals = 400) {
    const Real half = c.height / 2, y = std::abs(z - half);
    if (y >= half) {
        return 0;
    }
    const Real step = (half - y) / intervals;
    Real sum = 0;
    for (int i = 0; i <= intervals; ++i) {
        const Real weight = (i == 0 || i == intervals) ? 1 : (i % 2 ? 4 : 2);
        sum += weight * cross_shear_rate(c, c.density * c.acceleration * (y + i * step));
    }
    return sum * step / 3;
}

} // namespace ecc
