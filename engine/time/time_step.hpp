#pragma once
// Adaptive time step of the predictor-corrector (model.md section 6):
//
//     dt = C_cfl min( sqrt(h / max|a|),  h / (c_max + h max_ab(v_ab.r_ab/(r_ab^2 + 0.01 h^2))) )
//     dt = min(dt, alpha_2 rho dx^2 / max(mu_eff))        (viscous limit, switchable off)
//     dt = min(dt, 0.2 sqrt(m r0_f / EA))                  (fibre-link limit, with fibres)
//
// With the implicit incompressible pressure (incompressible.md, step 5) the acoustic limit
// gives way to
//
//     dt = min(C_a sqrt(h / max|a|), C_v h / max|v|, dt_max, 0.1 dx / max|v_part|)
//
// (C_v = velocity_cfl, C_a = acceleration_cfl), the last for the moving parts (a lifted
// cone moves a tenth of a spacing a step). C_a = 0.03 replaces C_cfl, a measured bound
// (perf/incompressible, "What bounds the implicit step"). A settled column's velocity noise
// and pressure error grow with dt (0.25-0.5 g dt of residual speed); a 2D column runs at
// dt = 0.66 h / sqrt(g H) and goes unstable by 0.93 (measured at two depths and two
// spacings): the depth sets the bound, not sqrt(h / g). At 0.03 the columns' layers are
// within 2 %.
//
// Two parts: TimeStepMaxima, which the passes of one force evaluation fill (each particle,
// or each thread's block, observes its values; blocks are merged), and compute_time_step,
// a pure function that turns the maxima into dt and names the criterion that limited it.
// A maximum is exact in floating point and independent of the order of observation, so the
// merged result does not depend on the number of threads or the blocking.
#include <optional>
#include <string_view>

#include "core/real.hpp"

namespace ecc {

enum class TimeStepCriterion {
    acceleration,
    acoustic,
    viscous,
    fibre_link,
    velocity,
    dt_max,
    moving_part
};

std::string_view to_string(TimeStepCriterion criterion);

// The maxima over one force evaluation. All start at 0: no observation means no limit from
// that criterion, and the artificial-viscosity term, like SPHysics's visc_dt, never drops
// below 0 (approaching pairs, with a negative v_ab.r_ab, cannot raise the acoustic dt above
// h/c_max). A NaN observed anywhere is kept (it wins every merge), so an unstable state
// gives a NaN dt instead of being silently skipped.
class TimeStepMaxima {
public:
    // |dv/dt| of a particle, every contribution included (pressure, viscous, gravity, wall,
    // fibre link).
    void observe_acceleration(Real magnitude) { keep_max(acceleration_, magnitude); }
    // c of a particle (EOS).
    void observe_sound_speed(Real c) { keep_max(sound_speed_, c); }
    // v_ab.r_ab/(r_ab^2 + 0.01 h^2) of a pair, or the largest over a particle's pairs
    // (MonaghanArtificialViscosity::pair_rate).
    void observe_pair_rate(Real rate) { keep_max(pair_rate_, rate); }
    // mu_eff of a particle.
    void observe_viscosity(Real mu_eff) { keep_max(viscosity_, mu_eff); }
    // |v| of a particle.
    void observe_speed(Real speed) { keep_max(speed_, speed); }

    void merge(const TimeStepMaxima& other) {
        keep_max(acceleration_, other.acceleration_);
        keep_max(sound_speed_, other.sound_speed_);
        keep_max(pair_rate_, other.pair_rate_);
        keep_max(viscosity_, other.viscosity_);
        keep_max(speed_, other.speed_);
    }

    Real acceleration() const { return acceleration_; }
    Real sound_speed() const { return sound_speed_; }
    Real pair_rate() const { return pair_rate_; }
    Real viscosity() const { return viscosity_; }
    Real speed() const { return speed_; }

private:
    static void keep_max(Real& current, Real value) {
        if (value > current || value != value) {
            current = value;
        }
    }

    Real acceleration_ = 0;
    Real sound_speed_ = 0;
    Real pair_rate_ = 0;
    Real viscosity_ = 0;
    Real speed_ = 0;
};

// 0.2 sqrt(m r0_f / EA): the period of one link's axial oscillation, m the fibre particle
// mass [kg], r0_f the link rest length [m], EA = E_f pi d_f^2/4 [N] (model.md section 5).
struct FibreLinkTimeStep {
    Real particle_mass;
    Real rest_length;
    Real axial_stiffness;
    Real coefficient = 0.2;
};

struct TimeStepParameters {
    Real smoothing_length; // h [m]
    Real particle_spacing; // dx [m]
    // rho in the viscous limit: the reference density rho0 [kg/m^3] (the spec's rho; the
    // weakly compressible density stays within ~1 % of it).
    Real density;
    Real cfl = 0.2;                 // C_cfl
    Real viscous_coefficient = 0.1; // alpha_2 (thesis)
    // Off for an implicit treatment of the viscous term.
    bool viscous_limit = true;
    // Absent when the case has no fibres.
    std::optional<FibreLinkTimeStep> fibre_link = std::nullopt;
    // The implicit incompressible pressure's rule instead of the acoustic limit: C_v, dt_max
    // [s] and the fastest moving part's speed [m/s] (0: none moves).
    struct Incompressible {
        Real acceleration_cfl = 0.03;
        Real velocity_cfl = 0.4;
        Real dt_max = 0.005;
        Real part_speed = 0;
    };
    std::optional<Incompressible> incompressible = std::nullopt;
};

struct TimeStep {
    Real dt;                      // [s]
    TimeStepCriterion limited_by; // the criterion that gave dt (the first on ties)
};

// The smallest dt over the criteria. A criterion whose maximum is 0 (no acceleration, no
// sound speed or flow, no viscosity) or that is switched off sets no limit; throws
// std::domain_error if none does. A NaN maximum gives a NaN dt.
TimeStep compute_time_step(const TimeStepParameters& parameters, const TimeStepMaxima& maxima);

// The next dt is the smaller of the two evaluations' (model.md section 6).
inline TimeStep smaller_time_step(const TimeStep& a, const TimeStep& b) {
    return b.dt < a.dt ? b : a;
}

} // namespace ecc
