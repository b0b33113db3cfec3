#pragma once
// One fibre inclined at theta to the crack normal, embedded L_s (short side) and
// L_l = L_f - L_s (long side), followed along an increasing crack opening delta
// (bridging.md section 2). The law is path dependent, so the fibre is an object that is
// advanced, never re-evaluated backwards.
//
// Each side i resists with the tension R_i(delta_i) = P_i(delta_i / cos theta) exp(f theta),
// where delta_i is that side's share of the crack opening and P_i its side law
// (single_side.hpp); the fibre bridges F = T cos theta with the common tension T.
// Both shares never decrease (neither slip reverses; the fibre's stretch is neglected).
//   stage 1, both sides debonding: delta_s = delta_l = delta / 2 (P_d does not depend on L_e).
//   stages 2 and 3: if the short side, taking all further opening, stays below the force that
//     would slip the long side further, the long side holds; otherwise both slip and
//     R_s(delta_s) = R_l(delta - delta_s) is solved by a bracketed root find (Brent), unless
//     even the long side taking all opening stays below the short side's resistance, when the
//     short side holds.
// Events are located exactly on delta by a bracketed root find: a side reaching its delta_0
// (debonding -> pull-out), a side reaching L_e + delta_0 (pulled out), and the tension
// exceeding (pi d_f^2 / 4) sigma_fu exp(-f' theta) (rupture). Pulled out and ruptured are final.
#include <limits>
#include <span>
#include <vector>

#include "bridging/material.hpp"

namespace ecc::bridging {

enum class SideBranch { debonding, pullout };
enum class FibreStatus { bridging, ruptured, pulled_out };

struct FibreState {
    double opening = 0.0;       // delta
    double short_opening = 0.0; // delta_s
    double long_opening = 0.0;  // delta_l
    SideBranch short_branch = SideBranch::debonding;
    SideBranch long_branch = SideBranch::debonding;
    FibreStatus status = FibreStatus::bridging;
    double tension = 0.0; // T = P exp(f theta), along the fibre
    // Opening at which the fibre ruptured or was pulled out (NaN while bridging).
    double final_opening = std::numeric_limits<double>::quiet_NaN();
};

class InclinedFibre {
public:
    // 0 <= theta < pi/2 bridges; theta >= pi/2 bridges nothing. 0 <= L_s <= L_f / 2.
    InclinedFibre(const Material& material, double theta, double short_embedment);

    // Advances to opening delta (>= the current one) and returns the bridging force F.
    double advance(double delta);

    const FibreState& state() const { return state_; }
    double bridging_force() const { return state_.tension * cos_theta_; }
    // 1, 2 or 3 as in bridging.md section 2 (0 once ruptured or pulled out).
    int stage() const;
    // Tension at which the fibre breaks: (pi d_f^2 / 4) sigma_fu exp(-f' theta).
    double rupture_tension() const { return rupture_tension_; }
    // Tension side i resists at opening share u on a given branch (the branch formula extended
    // past its range, so the path solver sees continuous functions between events).
    double short_resistance(double u, SideBranch branch) const;
    double long_resistance(double u, SideBranch branch) const;
    double short_full_debonding_slip() const { return short_.delta0; }
    double long_full_debonding_slip() const { return long_.delta0; }

private:
    struct Side {
        double embedment = 0.0;
        double delta0 = 0.0;
    };

    double resistance(const Side& side, double u, SideBranch branch) const;
    // The state at opening delta reached from `from` with no event in between.
    FibreState solve(const FibreState& from, double delta) const;

    Material material_;
    double cos_theta_ = 0.0;
    double snubbing_factor_ = 1.0; // exp(f theta)
    double rupture_tension_ = 0.0;
    Side short_;
    Side long_;
    FibreState state_;
};

// Bridging force F(delta) of one fibre along a non-decreasing sequence of openings.
std::vector<double> fibre_force_curve(const Material& material, double theta,
                                      double short_embedment, std::span<const double> openings);

} // namespace ecc::bridging
