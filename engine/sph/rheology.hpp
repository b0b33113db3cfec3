#pragma once
// Rheology of fresh ECC (model.md section 2, "Rheology"): the effective viscosity
// mu_eff(gdot) of four generalised-Newtonian laws behind one interface, and the shear rate
// gdot from the velocity gradient.
//
// Each law is a small value type with
//     Real mu_eff(Real gdot) const;   simd::RealBatch mu_eff(simd::RealBatch gdot) const;
//     Real max_viscosity() const;     // sup of mu_eff over gdot >= 0 (viscous time step)
// (the concept RheologyLaw). The scalar and the batch overload share one function template,
// as in sph/kernels.hpp. A run picks its law once, outside the pair loop, by visiting the
// Rheology variant and instantiating the loop on the law's type:
//     std::visit([&](const auto& law) { force_pass(particles, law); }, rheology);
// so there is no virtual call and no branch on the model per pair.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <variant>

#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

// Material defaults of model.md section 1 (fresh ECC-M45), SI units, and the parameters of
// the optional laws. Defaults that the spec leaves open are derived so that every yield-stress
// law has the Cross model's rest viscosity, mu_eff(0) = mu_0, and hence the same viscous
// time-step limit (model.md section 6): m = (mu_0 - mu_B)/tau_B, K_hb = mu_B with n = 1
// (Herschel-Bulkley then equals Bingham-Papanastasiou until a case sets a fitted K_hb, n),
// mu_max = mu_0. Derived defaults follow the members they are derived from in designated
// initialisers, e.g. RheologyParameters{.plastic_viscosity = 20} gives mu_0 = 20000 Pa s.
struct RheologyParameters {
    Real density = 2065;                                  // rho0 [kg/m^3]
    Real plastic_viscosity = 17;                          // mu_B [Pa s]
    Real yield_stress = 165;                              // tau_B [Pa]
    Real zero_shear_viscosity = 1000 * plastic_viscosity; // mu_0 [Pa s]
    // Bingham-Papanastasiou and Herschel-Bulkley regularisation exponent m [s].
    Real papanastasiou_exponent = (zero_shear_viscosity - plastic_viscosity) / yield_stress;
    Real consistency = plastic_viscosity;      // Herschel-Bulkley K_hb [Pa s^n]
    Real flow_index = 1;                       // Herschel-Bulkley n [-]
    Real power_law_cap = zero_shear_viscosity; // Herschel-Bulkley mu_max [Pa s]
};

template <class Law>
concept RheologyLaw = requires(const Law& law, Real gdot, simd::RealBatch gdot_batch) {
    { law.mu_eff(gdot) } -> std::same_as<Real>;
    { law.mu_eff(gdot_batch) } -> std::same_as<simd::RealBatch>;
    { law.max_viscosity() } -> std::same_as<Real>;
};

namespace detail {

// (1 - exp(-x))/x for x >= 0, finite at x = 0 (limit 1). expm1 keeps it accurate down to
// small x; below x = 1e-5 the Taylor series 1 - x/2 + x^2/6 is used, whose truncation
// error x^3/24 < 5e-17 is below double round-off, so the two branches join continuously.
template <class T>
T one_minus_exp_over_x(T x) {
    constexpr Real series_below = 1e-5;
    const T series = T(1) - x * (T(0.5) - x * T(Real(1) / 6));
    const T safe_x = xsimd::max(x, T(series_below));
    const T exact = -xsimd::expm1(-safe_x) / safe_x;
    return simd::select(x < T(series_below), series, exact);
}

} // namespace detail

// Cross model (default): mu_eff = (mu_0 + K mu_B gdot)/(1 + K gdot), K = mu_0/tau_B.
// mu_0 at rest; mu_B + tau_B/gdot (Bingham) at high shear, to a relative 1/(1 + K gdot).
class CrossRheology {
public:
    explicit CrossRheology(const RheologyParameters& p)
        : mu_0_(p.zero_shear_viscosity), mu_b_(p.plastic_viscosity),
          k_(p.zero_shear_viscosity / p.yield_stress) {}

    Real mu_eff(Real gdot) const { return mu_eff_of(gdot); }
    simd::RealBatch mu_eff(simd::RealBatch gdot) const { return mu_eff_of(gdot); }
    // Monotone between mu_0 (gdot = 0) and mu_B (gdot -> infinity).
    Real max_viscosity() const { return mu_0_ > mu_b_ ? mu_0_ : mu_b_; }

private:
    template <class T>
    T mu_eff_of(T gdot) const {
        const T k_gdot = T(k_) * gdot;
        return (T(mu_0_) + k_gdot * T(mu_b_)) / (T(1) + k_gdot);
    }

    Real mu_0_, mu_b_, k_;
};

// Bingham-Papanastasiou (Papanastasiou 1987): tau = mu_B gdot + tau_B (1 - exp(-m gdot)),
//     mu_eff = mu_B + tau_B (1 - exp(-m gdot))/gdot  ->  mu_B + tau_B m  as gdot -> 0.
class BinghamPapanastasiouRheology {
public:
    explicit BinghamPapanastasiouRheology(const RheologyParameters& p)
        : mu_b_(p.plastic_viscosity), tau_b_m_(p.yield_stress * p.papanastasiou_exponent),
          m_(p.papanastasiou_exponent) {}

    Real mu_eff(Real gdot) const { return mu_eff_of(gdot); }
    simd::RealBatch mu_eff(simd::RealBatch gdot) const { return mu_eff_of(gdot); }
    // Decreasing in gdot: the rest value.
    Real max_viscosity() const { return mu_b_ + tau_b_m_; }

private:
    template <class T>
    T mu_eff_of(T gdot) const {
        return T(mu_b_) + T(tau_b_m_) * detail::one_minus_exp_over_x(T(m_) * gdot);
    }

    Real mu_b_, tau_b_m_, m_;
};

// Herschel-Bulkley, regularised (Papanastasiou style):
//     mu_eff = min(K_hb gdot^(n-1), mu_max) + tau_B (1 - exp(-m gdot))/gdot.
// Regularisation: the yield term is Papanastasiou's (finite, tau_B m, at rest); the
// power-law term is clipped to mu_max. For n < 1 it diverges as gdot -> 0 and the clip
// acts below gdot_c = (mu_max/K_hb)^(1/(n-1)), where it is evaluated as K_hb gdot_c^(n-1)
// = mu_max (no pow(0, negative)); for n > 1 the clip bounds it at high shear, so that
// max_viscosity is finite. For n <= 1 mu_eff decreases monotonically in gdot.
class HerschelBulkleyRheology {
public:
    explicit HerschelBulkleyRheology(const RheologyParameters& p)
        : consistency_(p.consistency), exponent_(p.flow_index - 1), cap_(p.power_law_cap),
          tau_b_m_(p.yield_stress * p.papanastasiou_exponent), m_(p.papanastasiou_exponent),
          gdot_floor_(p.flow_index < 1
                          ? std::pow(p.power_law_cap / p.consistency, 1 / (p.flow_index - 1))
                          : std::numeric_limits<Real>::min()) {}

    Real mu_eff(Real gdot) const { return mu_eff_of(gdot); }
    simd::RealBatch mu_eff(simd::RealBatch gdot) const { return mu_eff_of(gdot); }
    // Attained at rest for n <= 1; for n > 1 an upper bound (the clipped power law at high
    // shear plus the yield term at rest).
    Real max_viscosity() const {
        return (exponent_ == 0 ? std::min(consistency_, cap_) : cap_) + tau_b_m_;
    }

private:
    // gdot_floor_ is gdot_c for n < 1, else the smallest normal Real: it keeps the batch
    // pow (exp((n - 1) log gdot)) off log 0, which would make pow(0, 0) a NaN for n = 1.
    template <class T>
    T mu_eff_of(T gdot) const {
        const T power_law =
            T(consistency_) * xsimd::pow(xsimd::max(gdot, T(gdot_floor_)), T(exponent_));
        return xsimd::min(power_law, T(cap_)) +
               T(tau_b_m_) * detail::one_minus_exp_over_x(T(m_) * gdot);
    }

    Real consistency_, exponent_, cap_, tau_b_m_, m_, gdot_floor_;
};

// Newtonian: mu_eff = mu_B.
class NewtonianRheology {
public:
    explicit NewtonianRheology(const RheologyParameters& p) : mu_(p.plastic_viscosity) {}

    Real mu_eff(Real) const { return mu_; }
    simd::RealBatch mu_eff(simd::RealBatch) const { return simd::RealBatch(mu_); }
    Real max_viscosity() const { return mu_; }

private:
    Real mu_;
};

static_assert(RheologyLaw<CrossRheology> && RheologyLaw<BinghamPapanastasiouRheology> &&
              RheologyLaw<HerschelBulkleyRheology> && RheologyLaw<NewtonianRheology>);

enum class RheologyModel { cross, bingham_papanastasiou, herschel_bulkley, newtonian };

using Rheology = std::variant<CrossRheology, BinghamPapanastasiouRheology, HerschelBulkleyRheology,
                              NewtonianRheology>;

inline Rheology make_rheology(RheologyModel model, const RheologyParameters& p) {
    switch (model) {
    case RheologyModel::bingham_papanastasiou:
        return BinghamPapanastasiouRheology(p);
    case RheologyModel::herschel_bulkley:
        return HerschelBulkleyRheology(p);
    case RheologyModel::newtonian:
        return NewtonianRheology(p);
    case RheologyModel::cross:
        break;
    }
    return CrossRheology(p);
}

inline Real max_viscosity(const Rheology& rheology) {
    return std::visit([](const auto& law) { return law.max_viscosity(); }, rheology);
}

// Velocity gradient of one particle, grad_v[i][j] = dv_i/dx_j (model.md section 3).
template <int D, class T = Real>
using VelocityGradient = std::array<std::array<T, D>, D>;

// gdot = sqrt(1/2 sum_ij E_ij E_ij), E_ij = dv_i/dx_j + dv_j/dx_i (model.md section 2),
// summed as 2 sum_i (dv_i/dx_i)^2 + sum_{i<j} (dv_i/dx_j + dv_j/dx_i)^2. For Real or
// simd::RealBatch entries.
template <int D, class T>
T shear_rate(const VelocityGradient<D, T>& grad_v) {
    static_assert(D == 2 || D == 3);
    T diagonal(0);
    T off_diagonal(0);
    for (int i = 0; i < D; ++i) {
        diagonal += grad_v[i][i] * grad_v[i][i];
        for (int j = i + 1; j < D; ++j) {
            const T e_ij = grad_v[i][j] + grad_v[j][i];
            off_diagonal += e_ij * e_ij;
        }
    }
    return xsimd::sqrt(T(2) * diagonal + off_diagonal);
}

} // namespace ecc
