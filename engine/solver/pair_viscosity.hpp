#pragma once
// The pair form of the viscous term (model.md section 6, "Note for the implicit step"):
// the single-pass SPH Laplacian of Morris, Fox & Zhu (1997) with a pair viscosity mu_ab,
//
//   (dv_a/dt)_visc = sum_b m_b g_ab (v_b - v_a),
//   g_ab = 2 mu_ab (-F_ab) r_ab^2 / (rho_a rho_b (r_ab^2 + 0.01 h^2))  >= 0,
//
// with grad_a W_ab = F_ab r_ab (F <= 0) from the raw kernel. With a constant mu it is
// (mu/rho) nabla^2 v: a Taylor expansion of v_b about a gives
// 2 sum_b V_b F_ab (v_a - v_b) = -nabla^2 v_a, since sum_b V_b r_i (grad W)_j = -delta_ij.
//
// Choices where model.md is silent:
// - mu_ab is the harmonic mean 2 mu_a mu_b / (mu_a + mu_b). Across a yield surface of the
//   Cross model mu_eff jumps by up to mu_0/mu_B = 1000; the harmonic mean is the pair
//   viscosity that keeps the shear stress continuous across such a jump (two layers in
//   series, as for the conductivity of layered media), so a plug does not drag the
//   sheared layer next to it with its own rest viscosity, as the arithmetic mean (the
//   Morris form's (mu_a + mu_b)/2) would. Where the Cross viscosity varies continuously but
//   steeply (the yield zone of bingham-poiseuille-2d: ~30x within two rows at H = 20 dx)
//   no mean is right: measured there, the harmonic mean lets the yield zone shear too much
//   (plug half-width 3.83 mm against 5.00, centre 8 % slow), the geometric mean
//   sqrt(mu_a mu_b) gives 4.38 mm and 16 % slow, the arithmetic 5.11 mm and 28 % slow;
//   the harmonic one stays, being the closest in velocity (cases/channel_flows.cpp).
// - The gradient is uncorrected (no Shepard or matrix correction, whatever the
//   kernel_correction key): then g_ab = g_ba, so the mass-weighted implicit operator with
//   the entries m_a m_b g_ab is symmetric positive definite (solver/viscous_system.hpp);
//   and the derivation above is for the raw kernel.
// The form conserves linear momentum exactly (m_a m_b g_ab (v_b - v_a) is antisymmetric).
#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

// mu_ab = 2 mu_a mu_b / (mu_a + mu_b), and 0 when both are 0.
template <class T>
T pair_viscosity(T mu_a, T mu_b) {
    const T sum = mu_a + mu_b;
    return simd::select(sum > T(0), T(2) * mu_a * mu_b / sum, T(0));
}

// g_ab above, from the kernel's gradient factor F_ab at r_ab^2 and eta^2 = 0.01 h^2, as
// one quotient (one division a pair): 4 mu_a mu_b (-F) r^2 / ((mu_a + mu_b) rho_a rho_b
// (r^2 + eta^2)), and 0 when mu_a + mu_b = 0.
template <class T>
T pair_viscous_coupling(T mu_a, T mu_b, T rho_a, T rho_b, T gradient_factor, T r2, Real eta2) {
    const T viscosity_sum = mu_a + mu_b;
    return simd::select(viscosity_sum > T(0),
                        T(-4) * mu_a * mu_b * gradient_factor * r2 /
                            (viscosity_sum * rho_a * rho_b * (r2 + T(eta2))),
                        T(0));
}

} // namespace ecc
