#include "bridging/single_side.hpp"

#include <cmath>
#include <numbers>

namespace ecc::bridging {

double full_debonding_slip(const Material& material, double embedment) {
    const double tau0 = material.interface.frictional_bond;
    const double ef_df = material.fibre.modulus * material.fibre.diameter;
    const double one_plus_eta = 1.0 + material.eta();
    const double l2 = embedment * embedment;
    double delta0 = 2.0 * tau0 * l2 * one_plus_eta / ef_df;
    if (material.delta0_form == Delta0Form::yang2008) {
        delta0 += std::sqrt(8.0 * material.interface.chemical_bond * l2 * one_plus_eta / ef_df);
    }
    return delta0;
}

double debonding_force(const Material& material, double slip) {
    const double d = material.fibre.diameter;
    const double work =
        material.interface.frictional_bond * slip + material.interface.chemical_bond;
    return std::numbers::pi *
           std::sqrt(work * material.fibre.modulus * d * d * d * (1.0 + material.eta()) / 2.0);
}

double pullout_force(const Material& material, double embedment, double delta0, double slip) {
    const double s = slip - delta0;
    return std::numbers::pi * material.interface.frictional_bond * (embedment - s) *
           (material.fibre.diameter + material.interface.slip_hardening * s);
}

double side_force(const Material& material, double embedment, double slip) {
    const double delta0 = full_debonding_slip(material, embedment);
    if (slip <= delta0) {
        return debonding_force(material, slip);
    }
    if (slip <= embedment + delta0) {
        return pullout_force(material, embedment, delta0, slip);
    }
    return 0.0;
}

} // namespace ecc::bridging
