#pragma once
// Density diffusion in the continuity equation (walls.md section 3):
//
//   d rho_a/dt += delta (2h) c0 sum_b [ (rho_a - rho_b) + rho^H_ab ] (r_ab . grad_a W_ab)
//                 / (r_ab^2 + 0.01 h^2) (m_b / rho_b)
//
// over fluid and fibre neighbours b, with rho^H_ab = rho0 ((1 + rho0 g (z_a - z_b) / B)^(1/7)
// - 1), the hydrostatic part of the density difference (Fourtakas et al. 2019, as
// DualSPHysics codes it), or rho^H_ab = 0 (Molteni & Colagrossi 2009). With grad_a W_ab =
// F r_ab and F <= 0, r_ab . grad_a W_ab = F r_ab^2 <= 0: the term shrinks density
// differences (beyond the hydrostatic ones with rho^H).
#include "core/real.hpp"
#include "core/simd.hpp"
#include "sph/equation_of_state.hpp"

namespace ecc {

struct DensityDiffusionTerm {
    Real coefficient = 0;   // delta (2h) c0, m^2/s; 0: no diffusion
    Real hydrostatic = 0;   // 1 with rho^H (fourtakas), 0 without (molteni)
    Real rho0 = 0;          // kg/m^3
    Real rho0_g_over_b = 0; // rho0 g / B (g: minus the vertical body force), 1/m
    Real eta2 = 0;          // 0.01 h^2, m^2

    // One pair's share of the sum above (without the coefficient): dz = z_a - z_b, F the
    // kernel's gradient factor, r2 = r_ab^2, volume = m_b / rho_b. The power's base is kept
    // >= 0: a padding lane (pair_loop::for_each_neighbour) is far away, where F = 0 must
    // not meet a NaN.
    template <class T>
    T pair_term(T rho_a, T rho_b, T dz, T gradient_factor, T r2, T volume) const {
        const T base = xsimd::max(T(1) + T(rho0_g_over_b) * dz, T(0));
        const T rho_h = T(hydrostatic * rho0) *
                        (xsimd::pow(base, T(Real(1) / TaitEquationOfState::gamma)) - T(1));
        return (rho_a - rho_b + rho_h) * gradient_factor * r2 / (r2 + T(eta2)) * volume;
    }
};

} // namespace ecc
