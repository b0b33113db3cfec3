#pragma once
// The artificial viscosity, a pair term added to the pressure bracket of the momentum
// equation (model.md section 3, "Momentum"):
//   d v_a/dt = - sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab + ...) grad W.
// (The tensile correction, the other such term, is in sph/tensile_correction.hpp.)
//
// Scalar Real and simd::RealBatch overloads share one function template each, as in
// sph/kernels.hpp; pair inputs are the pair's scalars, so the loops compute r_ab^2 and
// v_ab . r_ab once and reuse them.
#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

// Pi_ab = - alpha c_ab mu_ab / rho_ab,  mu_ab = h (v_ab . r_ab)/(r_ab^2 + 0.01 h^2)
//         if v_ab . r_ab < 0 (approaching), else 0;  c_ab, rho_ab arithmetic means.
class MonaghanArtificialViscosity {
public:
    static constexpr Real default_alpha = 0.5;

    explicit MonaghanArtificialViscosity(Real h, Real alpha = default_alpha)
        : h_(h), alpha_(alpha), eta2_(0.01 * h * h), alpha_h_(alpha * h) {}

    Real h() const { return h_; }
    Real alpha() const { return alpha_; }

    // (v_ab . r_ab)/(r_ab^2 + 0.01 h^2) [1/s], signed: mu_ab = h times it, and its maximum
    // over the pairs is the artificial-viscosity term of the time step (model.md section 6).
    Real pair_rate(Real v_dot_r, Real r2) const { return pair_rate_of(v_dot_r, r2); }
    simd::RealBatch pair_rate(simd::RealBatch v_dot_r, simd::RealBatch r2) const {
        return pair_rate_of(v_dot_r, r2);
    }

    Real pi(Real v_dot_r, Real r2, Real c_a, Real c_b, Real rho_a, Real rho_b) const {
        return pi_of(v_dot_r, r2, c_a, c_b, rho_a, rho_b);
    }
    simd::RealBatch pi(simd::RealBatch v_dot_r, simd::RealBatch r2, simd::RealBatch c_a,
                       simd::RealBatch c_b, simd::RealBatch rho_a, simd::RealBatch rho_b) const {
        return pi_of(v_dot_r, r2, c_a, c_b, rho_a, rho_b);
    }

private:
    template <class T>
    T pair_rate_of(T v_dot_r, T r2) const {
        return v_dot_r / (r2 + T(eta2_));
    }

    // c_ab / rho_ab = (c_a + c_b)/(rho_a + rho_b): the two halves cancel.
    template <class T>
    T pi_of(T v_dot_r, T r2, T c_a, T c_b, T rho_a, T rho_b) const {
        const T pi = T(-alpha_h_) * (c_a + c_b) * pair_rate_of(v_dot_r, r2) / (rho_a + rho_b);
        return simd::select(v_dot_r < T(0), pi, T(0));
    }

    Real h_, alpha_, eta2_, alpha_h_;
};

} // namespace ecc
