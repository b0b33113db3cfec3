#pragma once
// One side of a fibre: the pull-out force P against the slip delta_m of the fibre in the
// matrix, for an embedment L_e (bridging.md section 2).
#include "bridging/material.hpp"

namespace ecc::bridging {

// Full-debonding slip delta_0 for embedment L_e, in the form the material selects.
double full_debonding_slip(const Material& material, double embedment);

// Debonding branch: P_d = pi sqrt( (tau_0 delta_m + G_d) E_f d_f^3 (1 + eta) / 2 ).
double debonding_force(const Material& material, double slip);

// Pull-out branch: P_p = pi tau_0 (L_e - delta_m + delta_0) (d_f + beta (delta_m - delta_0)).
// Written as a polynomial valid for any slip; the caller keeps delta_0 < delta_m <= L_e + delta_0.
double pullout_force(const Material& material, double embedment, double delta0, double slip);

// The side law P(delta_m): debonding up to delta_0, pull-out up to L_e + delta_0, 0 beyond.
// Note the law as written jumps at delta_0: P_d(delta_0) = pi sqrt((tau_0 L_e d_f (1+eta))^2
// + G_d E_f d_f^3 (1+eta)/2) while P_p(delta_0) = pi tau_0 L_e d_f (the chemical bond G_d and
// the eta factor are lost at full debonding).
double side_force(const Material& material, double embedment, double slip);

} // namespace ecc::bridging
