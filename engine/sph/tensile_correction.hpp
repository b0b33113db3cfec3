#pragma once
// Monaghan's tensile-instability correction, a pair term added to the pressure bracket of
// the momentum equation (model.md section 3, "Options"). Scalar Real and simd::RealBatch
// overloads share one function template each, as in sph/kernels.hpp.
#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

// Artificial pressure against the tensile instability (Monaghan 2000, JCP 159, 290-311),
// exactly as SPHysics codes it (SPHYSICS2D celij_*_2D.f, "Tensile correction"; the same
// constants in DualSPHysics's cubic-spline path):
//
//     term_ab = (R_a + R_b) f_ab^4,   f_ab = W(r_ab) / W(dx),
//     R_a = 0.2 |P_a|/rho_a^2   if P_a <= 0,     R_a = 0.01 P_a/rho_a^2   if P_a > 0,
//
// added to P_a/rho_a^2 + P_b/rho_b^2 in the momentum bracket. W is the plain kernel value
// (SPHysics: "a non-normalized kernel"), not the Shepard-corrected one, and dx the initial
// particle spacing. Monaghan (2000) gives eps = 0.2 for negative pressure with n = 4; the
// 0.01 for positive pressure is SPHysics's per-particle version of his 0.01 (P_a/rho_a^2 +
// P_b/rho_b^2) for pairs under compression. R_a is a particle property, a select and a
// product of P_a/rho_a^2 (particle_coefficient), which the pass already has; pass R_a, R_b
// to the pair term.
class TensileCorrection {
public:
    static constexpr int exponent = 4;
    static constexpr Real negative_pressure_coefficient = 0.2;
    static constexpr Real positive_pressure_coefficient = 0.01;

    // kernel_at_dx = W(dx) of the run's kernel and smoothing length.
    explicit TensileCorrection(Real kernel_at_dx) : inv_kernel_at_dx_(1 / kernel_at_dx) {}

    template <class Kernel>
    static TensileCorrection for_kernel(const Kernel& w, Real dx) {
        return TensileCorrection(w.value(dx));
    }

    // R_a from the pressure term P_a/rho_a^2 (which has P_a's sign), in its units
    // [m^5/(kg s^2)].
    static Real particle_coefficient(Real pressure_term) {
        return particle_coefficient_of(pressure_term);
    }
    static simd::RealBatch particle_coefficient(simd::RealBatch pressure_term) {
        return particle_coefficient_of(pressure_term);
    }

    // (R_a + R_b) (W_ab / W(dx))^4 with W_ab the plain kernel value of the pair.
    Real pair_term(Real w_ab, Real r_a, Real r_b) const { return pair_term_of(w_ab, r_a, r_b); }
    simd::RealBatch pair_term(simd::RealBatch w_ab, simd::RealBatch r_a,
                              simd::RealBatch r_b) const {
        return pair_term_of(w_ab, r_a, r_b);
    }

private:
    template <class T>
    static T particle_coefficient_of(T pressure_term) {
        const T coefficient = simd::select(pressure_term > T(0), T(positive_pressure_coefficient),
                                           T(-negative_pressure_coefficient));
        return coefficient * pressure_term;
    }

    template <class T>
    T pair_term_of(T w_ab, T r_a, T r_b) const {
        static_assert(exponent == 4, "f^n is computed as (f^2)^2");
        const T f = w_ab * T(inv_kernel_at_dx_);
        const T f2 = f * f;
        return (r_a + r_b) * (f2 * f2);
    }

    Real inv_kernel_at_dx_;
};

} // namespace ecc
