#pragma once
// The wall interface law (walls.md section 2): the wall passes a shear stress tau_w and
//
//     |tau_w| <= tau_0i : no slip
//     |tau_w|  > tau_0i : slip at u_s = (|tau_w| - tau_0i) / eta_i along tau_w
//
// Discretised at each dummy w (boundary/dummy_walls.hpp). The dummy fits its fluid
// neighbours f (weights W_wf) with u_t(z) = u_s + gamma z + beta z^2, z_f the height of f
// above the dummy's face and u_t the tangential velocity relative to the wall: for a given
// u_s the least-squares gamma is gamma_0 - c u_s, so the wall stress mu gamma = A - K u_s
// (A = mu gamma_0, K = mu c, mu the neighbours' Shepard-mean viscosity), and the law solves
// in closed form:
//
//     u_s = max(0, |A| - tau_0i) / (eta_i + K)  along A.
//
// The fit is exact for the channel solutions of walls.md section 2 (a parabola), so u_s is
// the exact slip once the profile is. Where the dummy's fluid heights hardly spread (the
// deeper layers) the fit drops beta: u_t = u_s + gamma z. The dummy's own tangential
// velocity is the fitted profile continued to its depth, v_wall + u_t(-depth): Adami's
// mirror 2 (v_wall + u_s) - v~_w would be too fast by ~gamma dx at the deeper layers, whose
// v~_w comes from the first fluid row only (measured: u_s 7 % high at H = 20 dx, 5 % at
// 40 dx). Its normal velocity stays the mirror's. A dummy deeper than 4 times its fluid's
// mean height (a deep layer that sees only fluid pressed onto the face) takes the mirror:
// continuing a slope fitted over a sliver of heights that far would amplify its noise.
//
// Choices where walls.md is silent:
// - u_s is evaluated with the passes, from the fluid's velocities and the last evaluation's
//   viscosity, and frozen through the implicit viscous step with the rest of v*_w: the
//   step's system stays the symmetric one of no-slip walls, and a linear solve.
// - The law is continuous at tau_0i (u_s = 0 there) and needs no regularisation: u_s is
//   explicit, not an unknown of the solve. The limits: tau_0i -> infinity is no slip;
//   tau_0i = 0 is Navier slip with slip length mu / eta_i; eta_i = 0 with tau_0i = 0 is free
//   slip (tau_w = A - K u_s = 0).
#include <array>
#include <cmath>

#include "core/real.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

// The law a run's dummy walls follow, chosen once outside the loops.
struct NoSlip {};
struct InterfaceSlip {
    Real yield_stress = 0;     // tau_0i, Pa
    Real slip_coefficient = 0; // eta_i, Pa s/m
};

// The weighted moments of one dummy's neighbours that the fit needs.
template <int D>
struct SlipMoments {
    using T = pair_loop::Batch;
    T z1 = T(0), z2 = T(0), z3 = T(0), z4 = T(0), viscosity = T(0);
    std::array<T, D> z1v, z2v; // sum W z^k v_f (the fluid's velocity, not yet relative)

    SlipMoments() {
        z1v.fill(T(0));
        z2v.fill(T(0));
    }

    // z below 0 (a particle within the face margin, behind the face) counts as 0: the fit's
    // moments then keep c >= 0 (below).
    [[gnu::always_inline]] void add(const T& kernel, const T& height, const std::array<T, D>& v,
                                    const T& mu) {
        const T z = xsimd::max(height, T(0));
        const T wz = kernel * z, wz2 = wz * z;
        z1 = z1 + wz;
        z2 = z2 + wz2;
        z3 = z3 + wz2 * z;
        z4 = z4 + wz2 * z * z;
        viscosity = viscosity + kernel * mu;
        for (int d = 0; d < D; ++d) {
            z1v[d] = z1v[d] + wz * v[d];
            z2v[d] = z2v[d] + wz2 * v[d];
        }
    }
};

// The wall's velocity profile as a dummy fits it: the slip u_s and, for the dummy's own
// velocity, the fitted profile u_t(z) = u_s + gamma z + beta z^2 continued to its depth.
template <int D>
struct WallProfile {
    std::array<Real, D> slip{};
    std::array<Real, D> slope{};     // gamma
    std::array<Real, D> curvature{}; // beta
    Real mean_height = 0;            // sum W z / sum W of the fluid it was fitted to
    // u_t at height z above the face (a dummy: z = -depth), relative to the wall.
    std::array<Real, D> at(Real z) const {
        std::array<Real, D> u;
        for (int d = 0; d < D; ++d) {
            u[d] = slip[d] + (slope[d] + curvature[d] * z) * z;
        }
        return u;
    }
};

// The wall profile of a dummy with unit normal n (into the fluid) and wall velocity v_wall,
// from its moments and its Shepard sum `weight` (sum W_wf > 0).
template <int D>
WallProfile<D> wall_profile(const SlipMoments<D>& m, Real weight, const std::array<Real, D>& n,
                            const std::array<Real, D>& v_wall, const InterfaceSlip& law) {
    using pair_loop::total;
    const Real s1 = total(m.z1), s2 = total(m.z2), s3 = total(m.z3), s4 = total(m.z4);
    const Real mu = total(m.viscosity) / weight;
    std::array<Real, D> q1, q2; // sum W z^k u_t, relative to the wall and tangential
    Real q1n = 0, q2n = 0;
    for (int d = 0; d < D; ++d) {
        q1[d] = total(m.z1v[d]) - v_wall[d] * s1;
        q2[d] = total(m.z2v[d]) - v_wall[d] * s2;
        q1n += q1[d] * n[d];
        q2n += q2[d] * n[d];
    }
    for (int d = 0; d < D; ++d) {
        q1[d] -= q1n * n[d];
        q2[d] -= q2n * n[d];
    }
    WallProfile<D> out;
    out.mean_height = s1 / weight;
    if (!(s2 > 0)) {
        return out;
    }
    // gamma = gamma_0 - c u_s (and beta = beta_0 - b u_s): the quadratic fit where the heights
    // spread enough for its normal equations (the first layer over two lattice rows:
    // det = 0.24 s2 s4), else the linear one (beta = 0). c >= 0 for heights >= 0.
    const Real det = s2 * s4 - s3 * s3;
    const bool quadratic = det > 0.05 * s2 * s4;
    const Real c = quadratic ? (s4 * s1 - s3 * s2) / det : s1 / s2;
    const Real b = quadratic ? (s2 * s2 - s3 * s1) / det : 0;
    std::array<Real, D> gamma0, beta0;
    Real a2 = 0;
    for (int d = 0; d < D; ++d) {
        gamma0[d] = quadratic ? (s4 * q1[d] - s3 * q2[d]) / det : q1[d] / s2;
        beta0[d] = quadratic ? (s2 * q2[d] - s3 * q1[d]) / det : 0;
        a2 += mu * gamma0[d] * mu * gamma0[d];
    }
    const Real resistance = law.slip_coefficient + mu * c;
    const Real stress = std::sqrt(a2); // |A|, the wall stress at u_s = 0
    const Real speed =
        stress > law.yield_stress && resistance > 0 ? (stress - law.yield_stress) / resistance : 0;
    for (int d = 0; d < D; ++d) {
        out.slip[d] = speed > 0 ? speed * mu * gamma0[d] / stress : 0;
        out.slope[d] = gamma0[d] - c * out.slip[d];
        out.curvature[d] = beta0[d] - b * out.slip[d];
    }
    return out;
}

} // namespace ecc
