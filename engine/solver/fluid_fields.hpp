#pragma once
// The solver's per-particle arrays, registered as run-time fields of the fluid Particles so
// that every re-sort moves them with the rest. One struct names them; the passes and the
// integrator reach them through it.
#include <array>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

template <int D>
struct FluidFields {
    // The correction matrix L_a is stored only when the gradient correction needs it.
    FluidFields(Particles& p, bool with_correction_matrix);

    // Rates of the current evaluation: d rho/dt, dv/dt, dr/dt (v or the XSPH velocity).
    AlignedVector<Real>& drho;
    std::array<AlignedVector<Real>*, D> dv;
    std::array<AlignedVector<Real>*, D> dx;
    // The state at the start of the step (predictor-corrector, model.md section 6).
    AlignedVector<Real>& rho_start;
    std::array<AlignedVector<Real>*, D> v_start;
    std::array<AlignedVector<Real>*, D> x_start;
    // Pass 1 results: the Shepard sum S_a, the correction matrix L_a (row-major; only with
    // the gradient correction), the shear rate and the effective viscosity. (The viscous
    // stress, used only by pass 2 of the same evaluation, is in solver/force_terms.hpp.)
    AlignedVector<Real>& shepard;
    std::array<AlignedVector<Real>*, D * D> correction{};
    AlignedVector<Real>& shear_rate;
    AlignedVector<Real>& mu_eff;
};

template <int D>
FluidFields<D>::FluidFields(Particles& p, bool with_correction_matrix)
    : drho(p.add_real_field("drho_dt")), rho_start(p.add_real_field("rho_start")),
      shepard(p.add_real_field("shepard_sum")), shear_rate(p.add_real_field("shear_rate")),
      mu_eff(p.add_real_field("mu_eff")) {
    static constexpr const char* axis[3] = {"x", "y", "z"};
    for (int d = 0; d < D; ++d) {
        dv[d] = &p.add_real_field(std::string("dv_dt_") + axis[d]);
        dx[d] = &p.add_real_field(std::string("dx_dt_") + axis[d]);
        v_start[d] = &p.add_real_field(std::string("v_start_") + axis[d]);
        x_start[d] = &p.add_real_field(std::string("x_start_") + axis[d]);
    }
    for (int k = 0; with_correction_matrix && k < D * D; ++k) {
        correction[k] = &p.add_real_field("correction_" + std::to_string(k));
    }
}

} // namespace ecc
