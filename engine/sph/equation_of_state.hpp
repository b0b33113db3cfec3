#pragma once
// Tait equation of state (Monaghan 1994; model.md section 3, "Equation of state"):
//
//     P = B ((rho/rho0)^7 - 1),   c = c0 (rho/rho0)^3,   B = rho0 c0^2 / 7,
//     c0 = coef_c sqrt(|g| H_ref),
//
// and the hydrostatic initial density that is its exact inverse for P = rho0 |g| depth.
// Pressure and sound speed come for a scalar Real and for a simd::RealBatch from one
// function template each (as in sph/kernels.hpp); the integer powers are products, not pow.
#include <cmath>

#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

class TaitEquationOfState {
public:
    static constexpr int gamma = 7;

    TaitEquationOfState(Real rho0, Real c0)
        : rho0_(rho0), c0_(c0), stiffness_(rho0 * c0 * c0 / gamma) {}

    // c0 = coef_c sqrt(|g| H_ref): coef_c is SPHysics's "coefficient of speed of sound"
    // (default 10), H_ref the case's fill height.
    static TaitEquationOfState from_fill_height(Real rho0, Real coef_c, Real gravity,
                                                Real fill_height) {
        return {rho0, coef_c * std::sqrt(gravity * fill_height)};
    }

    Real rho0() const { return rho0_; }
    Real c0() const { return c0_; }
    // B = rho0 c0^2 / gamma [Pa].
    Real stiffness() const { return stiffness_; }

    Real pressure(Real rho) const { return pressure_of(rho); }
    simd::RealBatch pressure(simd::RealBatch rho) const { return pressure_of(rho); }
    Real sound_speed(Real rho) const { return sound_speed_of(rho); }
    simd::RealBatch sound_speed(simd::RealBatch rho) const { return sound_speed_of(rho); }

    // The density of pressure p: rho = rho0 (p / B + 1)^(1/gamma), the Tait law inverted.
    Real density(Real p) const { return rho0_ * std::pow(p / stiffness_ + 1, Real(1) / gamma); }

    // rho = rho0 (1 + rho0 |g| depth / B)^(1/gamma), depth = z_top - z: the density whose
    // Tait pressure is the hydrostatic rho0 |g| depth.
    Real hydrostatic_density(Real depth, Real gravity) const {
        return rho0_ * std::pow(1 + rho0_ * gravity * depth / stiffness_, Real(1) / gamma);
    }

private:
    template <class T>
    T pressure_of(T rho) const {
        const T x = rho / T(rho0_);
        const T x3 = x * x * x;
        return T(stiffness_) * (x3 * x3 * x - T(1));
    }

    template <class T>
    T sound_speed_of(T rho) const {
        const T x = rho / T(rho0_);
        return T(c0_) * (x * x * x);
    }

    Real rho0_, c0_, stiffness_;
};

} // namespace ecc
