#pragma once
// Smoothing kernels (model.md section 3, "Kernel"), 2D and 3D, support 2h.
//
// Each kernel gives the value W(r) and the gradient factor F(r), defined by
//     grad_a W_ab = F(r_ab) * (r_a - r_b),    F = (dW/dr) / r,
// which stays finite at r = 0 and saves a division in the pair loop. Each comes for a
// scalar Real and for a simd::RealBatch (one lane per neighbour), both from one function
// template, so the two cannot disagree; beyond the support both return exactly 0.
#include <numbers>

#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

enum class KernelType { cubic_spline, wendland_c2 };

// Cubic spline (Monaghan 1992), q = r/h:
//   W = alpha_d (1 - 3/2 q^2 + 3/4 q^3)  for q <= 1,   alpha_d/4 (2 - q)^3  for 1 < q <= 2,
//   alpha_d = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D.
template <int D>
class CubicSplineKernel {
    static_assert(D == 2 || D == 3);

public:
    static constexpr KernelType type = KernelType::cubic_spline;

    explicit CubicSplineKernel(Real h)
        : h_(h), inv_h_(1 / h), alpha_(D == 2 ? 10 / (7 * std::numbers::pi_v<Real> * h * h)
                                              : 1 / (std::numbers::pi_v<Real> * h * h * h)),
          gradient_scale_(alpha_ / (h * h)) {}

    Real h() const { return h_; }
    Real support_radius() const { return 2 * h_; }

    Real value(Real r) const { return value_of(r); }
    simd::RealBatch value(simd::RealBatch r) const { return value_of(r); }
    Real gradient_factor(Real r) const { return gradient_factor_of(r); }
    simd::RealBatch gradient_factor(simd::RealBatch r) const { return gradient_factor_of(r); }

private:
    template <class T>
    T value_of(T r) const {
        const T q = r * inv_h_;
        const T two_minus_q = T(2) - q;
        const T inner = T(1) + q * q * (T(-1.5) + T(0.75) * q);
        const T outer = T(0.25) * two_minus_q * two_minus_q * two_minus_q;
        return T(alpha_) * simd::select(q <= T(1), inner, simd::select(q <= T(2), outer, T(0)));
    }

    // dW/dq = alpha_d (-3 q + 9/4 q^2) for q <= 1, -3/4 alpha_d (2 - q)^2 for 1 < q <= 2;
    // F = dW/dq / (h^2 q).
    template <class T>
    T gradient_factor_of(T r) const {
        const T q = r * inv_h_;
        const T two_minus_q = T(2) - q;
        const T inner = T(-3) + T(2.25) * q;
        // q > 1 in this branch; the max keeps the unused lanes of q <= 1 finite.
        const T outer = T(-0.75) * two_minus_q * two_minus_q / xsimd::max(q, T(1));
        return T(gradient_scale_) *
               simd::select(q <= T(1), inner, simd::select(q <= T(2), outer, T(0)));
    }

    Real h_, inv_h_, alpha_, gradient_scale_;
};

// Wendland C2 (Wendland 1995), q = r/h, support 2h:
//   W = alpha_d (1 - q/2)^4 (2 q + 1),   alpha_d = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D;
//   dW/dq = -5 alpha_d q (1 - q/2)^3, so F = -5 alpha_d (1 - q/2)^3 / h^2.
template <int D>
class WendlandC2Kernel {
    static_assert(D == 2 || D == 3);

public:
    static constexpr KernelType type = KernelType::wendland_c2;

    explicit WendlandC2Kernel(Real h)
        : h_(h), inv_h_(1 / h), alpha_(D == 2 ? 7 / (4 * std::numbers::pi_v<Real> * h * h)
                                              : 21 / (16 * std::numbers::pi_v<Real> * h * h * h)),
          gradient_scale_(-5 * alpha_ / (h * h)) {}

    Real h() const { return h_; }
    Real support_radius() const { return 2 * h_; }

    Real value(Real r) const { return value_of(r); }
    simd::RealBatch value(simd::RealBatch r) const { return value_of(r); }
    Real gradient_factor(Real r) const { return gradient_factor_of(r); }
    simd::RealBatch gradient_factor(simd::RealBatch r) const { return gradient_factor_of(r); }

private:
    template <class T>
    T value_of(T r) const {
        const T q = r * inv_h_;
        const T s = xsimd::max(T(1) - T(0.5) * q, T(0));
        const T s2 = s * s;
        return T(alpha_) * s2 * s2 * (T(2) * q + T(1));
    }

    template <class T>
    T gradient_factor_of(T r) const {
        const T q = r * inv_h_;
        const T s = xsimd::max(T(1) - T(0.5) * q, T(0));
        return T(gradient_scale_) * s * s * s;
    }

    Real h_, inv_h_, alpha_, gradient_scale_;
};

} // namespace ecc
