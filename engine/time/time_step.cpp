#include "time/time_step.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ecc {

namespace {

constexpr Real unlimited = std::numeric_limits<Real>::infinity();

// Keeps the smallest candidate; on a tie the earlier criterion stays. A NaN candidate
// replaces any number, so NaN maxima surface as a NaN dt.
void consider(TimeStep& best, Real dt, TimeStepCriterion criterion) {
    if (dt < best.dt || std::isnan(dt)) {
        best = {dt, criterion};
    }
}

} // namespace

std::string_view to_string(TimeStepCriterion criterion) {
    switch (criterion) {
    case TimeStepCriterion::acceleration:
        return "acceleration";
    case TimeStepCriterion::acoustic:
        return "acoustic";
    case TimeStepCriterion::viscous:
        return "viscous";
    case TimeStepCriterion::fibre_link:
        return "fibre_link";
    case TimeStepCriterion::velocity:
        return "velocity";
    case TimeStepCriterion::dt_max:
        return "dt_max";
    case TimeStepCriterion::moving_part:
        return "moving_part";
    }
    return "unknown";
}

TimeStep compute_time_step(const TimeStepParameters& p, const TimeStepMaxima& maxima) {
    const Real h = p.smoothing_length;
    TimeStep best{unlimited, TimeStepCriterion::acceleration};

    if (maxima.acceleration() != 0) {
        const Real cfl = p.incompressible ? p.incompressible->acceleration_cfl : p.cfl;
        consider(best, cfl * std::sqrt(h / maxima.acceleration()), TimeStepCriterion::acceleration);
    }
    // pair_rate() >= 0 (TimeStepMaxima), so the denominator is 0 only with no sound speed
    // and no separating pair.
    const Real signal_speed = maxima.sound_speed() + h * maxima.pair_rate();
    if (p.incompressible) {
        const auto& rule = *p.incompressible;
        if (maxima.speed() != 0) {
            consider(best, rule.velocity_cfl * h / maxima.speed(), TimeStepCriterion::velocity);
        }
        consider(best, rule.dt_max, TimeStepCriterion::dt_max);
        if (rule.part_speed > 0) {
            consider(best, 0.1 * p.particle_spacing / rule.part_speed,
                     TimeStepCriterion::moving_part);
        }
    } else if (signal_speed != 0) {
        consider(best, p.cfl * h / signal_speed, TimeStepCriterion::acoustic);
    }
    if (p.viscous_limit && maxima.viscosity() != 0) {
        consider(best,
                 p.viscous_coefficient * p.density * p.particle_spacing * p.particle_spacing /
                     maxima.viscosity(),
                 TimeStepCriterion::viscous);
    }
    if (p.fibre_link && p.fibre_link->axial_stiffness != 0) {
        const FibreLinkTimeStep& link = *p.fibre_link;
        consider(best,
                 link.coefficient *
                     std::sqrt(link.particle_mass * link.rest_length / link.axial_stiffness),
                 TimeStepCriterion::fibre_link);
    }

    if (best.dt == unlimited) {
        throw std::domain_error("time step: no criterion limits dt (no acceleration, sound "
                                "speed, viscosity or fibre link observed)");
    }
    return best;
}

} // namespace ecc
