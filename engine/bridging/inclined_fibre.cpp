#include "bridging/inclined_fibre.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bridging/bracketed_root.hpp"
#include "bridging/single_side.hpp"

namespace ecc::bridging {

namespace {

// Root-finding tolerances: far below any physical length, so the results are exact to
// rounding (a slip error of 1e-21 m moves a side's force by ~1e-17 N).
constexpr double share_tolerance = 1e-21; // m of opening share
constexpr double event_tolerance = 1e-18; // m of crack opening

enum class Event { short_debonded, long_debonded, short_pulled_out, long_pulled_out, rupture };
constexpr std::array all_events{Event::short_debonded, Event::long_debonded,
                                Event::short_pulled_out, Event::long_pulled_out, Event::rupture};

} // namespace

InclinedFibre::InclinedFibre(const Material& material, double theta, double short_embedment)
    : material_(material) {
    const double half_length = material.fibre.length / 2.0;
    if (!(short_embedment >= 0.0) || short_embedment > half_length * (1.0 + 1e-12)) {
        throw std::invalid_argument("InclinedFibre: short embedment outside [0, L_f/2]");
    }
    cos_theta_ = std::cos(theta);
    snubbing_factor_ = std::exp(material.interface.snubbing * theta);
    rupture_tension_ = material.fibre.area() * material.fibre.strength *
                       std::exp(-material.fibre.strength_reduction * theta);
    short_.embedment = short_embedment;
    long_.embedment = material.fibre.length - short_embedment;
    short_.delta0 = full_debonding_slip(material, short_.embedment);
    long_.delta0 = full_debonding_slip(material, long_.embedment);
    state_.tension = short_resistance(0.0, SideBranch::debonding);
    if (theta >= std::numbers::pi / 2.0 || cos_theta_ <= 0.0 || short_embedment == 0.0) {
        // Parallel to the crack, or nothing embedded on one side: no bridging at all.
        state_.status = FibreStatus::pulled_out;
        state_.tension = 0.0;
        state_.final_opening = 0.0;
    }
}

double InclinedFibre::resistance(const Side& side, double u, SideBranch branch) const {
    const double slip = u / cos_theta_;
    const double p = branch == SideBranch::debonding
                         ? debonding_force(material_, slip)
                         : pullout_force(material_, side.embedment, side.delta0, slip);
    return p * snubbing_factor_;
}

double InclinedFibre::short_resistance(double u, SideBranch branch) const {
    return resistance(short_, u, branch);
}

double InclinedFibre::long_resistance(double u, SideBranch branch) const {
    return resistance(long_, u, branch);
}

int InclinedFibre::stage() const {
    if (state_.status != FibreStatus::bridging) {
        return 0;
    }
    if (state_.short_branch == SideBranch::debonding) {
        return 1;
    }
    return state_.long_branch == SideBranch::debonding ? 2 : 3;
}

FibreState InclinedFibre::solve(const FibreState& from, double delta) const {
    FibreState s = from;
    s.opening = delta;
    const auto rs = [&](double u) { return resistance(short_, u, from.short_branch); };
    const auto rl = [&](double u) { return resistance(long_, u, from.long_branch); };
    if (from.short_branch == SideBranch::debonding && from.long_branch == SideBranch::debonding) {
        // Stage 1: equal split (both sides start at 0 and P_d is the same function on both).
        s.short_opening = delta / 2.0;
        s.long_opening = delta / 2.0;
        s.tension = rs(delta / 2.0);
        return s;
    }
    const double a = from.short_opening;
    const double b = from.long_opening;
    const double short_takes_all = rs(delta - b);
    const double long_holds_at = rl(b);
    if (short_takes_all <= long_holds_at) {
        // The short side cannot carry the force that would slip the long side further.
        s.short_opening = delta - b;
        s.long_opening = b;
        s.tension = short_takes_all;
        return s;
    }
    const double h_a = rs(a) - rl(delta - a);
    if (h_a >= 0.0) {
        // Even with all further opening on the long side, it stays below the short side's
        // resistance: the short side holds.
        s.short_opening = a;
        s.long_opening = delta - a;
        s.tension = rl(delta - a);
        return s;
    }
    // Both slip: force balance R_s(u) = R_l(delta - u), bracketed on [a, delta - b].
    const auto balance = [&](double u) { return rs(u) - rl(delta - u); };
    const double u =
        brent_root(balance, a, delta - b, h_a, short_takes_all - long_holds_at, share_tolerance);
    s.short_opening = u;
    s.long_opening = delta - u;
    s.tension = rs(u);
    return s;
}

double InclinedFibre::advance(double delta) {
    if (delta < state_.opening) {
        throw std::invalid_argument("InclinedFibre::advance: the opening must not decrease");
    }
    if (state_.status != FibreStatus::bridging) {
        state_.opening = delta;
        return 0.0;
    }
    // Event indicators: negative before the event, zero at it.
    const auto active = [](Event e, const FibreState& s) {
        switch (e) {
        case Event::short_debonded:
            return s.short_branch == SideBranch::debonding;
        case Event::long_debonded:
            return s.long_branch == SideBranch::debonding;
        case Event::short_pulled_out:
            return s.short_branch == SideBranch::pullout;
        case Event::long_pulled_out:
            return s.long_branch == SideBranch::pullout;
        case Event::rupture:
            return true;
        }
        return false;
    };
    const auto indicator = [this](Event e, const FibreState& s) {
        switch (e) {
        case Event::short_debonded:
            return s.short_opening / cos_theta_ - short_.delta0;
        case Event::long_debonded:
            return s.long_opening / cos_theta_ - long_.delta0;
        case Event::short_pulled_out:
            return s.short_opening / cos_theta_ - (short_.embedment + short_.delta0);
        case Event::long_pulled_out:
            return s.long_opening / cos_theta_ - (long_.embedment + long_.delta0);
        case Event::rupture:
            return s.tension - rupture_tension_;
        }
        return 0.0;
    };

    FibreState from = state_;
    for (;;) {
        const FibreState trial = solve(from, delta);
        bool any = false;
        Event first = Event::rupture;
        double first_at = delta;
        for (const Event e : all_events) {
            if (!active(e, from) || !(indicator(e, trial) > 0.0)) {
                continue;
            }
            const auto along = [&](double d) { return indicator(e, solve(from, d)); };
            const double at = brent_root(along, from.opening, delta, indicator(e, from),
                                         indicator(e, trial), event_tolerance);
            if (!any || at < first_at) {
                any = true;
                first = e;
                first_at = at;
            }
        }
        if (!any) {
            state_ = trial;
            return bridging_force();
        }
        FibreState at = solve(from, first_at);
        switch (first) {
        case Event::short_debonded:
            at.short_branch = SideBranch::pullout;
            break;
        case Event::long_debonded:
            at.long_branch = SideBranch::pullout;
            break;
        case Event::short_pulled_out:
        case Event::long_pulled_out:
        case Event::rupture:
            state_ = at;
            state_.status =
                first == Event::rupture ? FibreStatus::ruptured : FibreStatus::pulled_out;
            state_.final_opening = first_at;
            state_.opening = delta;
            state_.tension = 0.0;
            return 0.0;
        }
        // The new branch's resistance applies from the event on.
        from = solve(at, first_at);
    }
}

std::vector<double> fibre_force_curve(const Material& material, double theta,
                                      double short_embedment, std::span<const double> openings) {
    InclinedFibre fibre(material, theta, short_embedment);
    std::vector<double> force;
    force.reserve(openings.size());
    for (const double delta : openings) {
        force.push_back(fibre.advance(delta));
    }
    return force;
}

} // namespace ecc::bridging
