#pragma once
// Material of the hardened-state fibre-bridging law (bridging.md section 2): the fibre,
// the matrix, the fibre/matrix interface and the fibre volume fraction. SI units (m, N, Pa).
#include <numbers>
#include <optional>

namespace ecc::bridging {

// PVA fibre of the Yang et al. (2008) set.
struct FibreParams {
    double length = 12e-3;            // L_f
    double diameter = 0.039e-3;       // d_f
    double modulus = 22e9;            // E_f
    double strength = 1060e6;         // apparent strength sigma_fu
    double strength_reduction = 0.33; // f'

    double area() const { return std::numbers::pi * diameter * diameter / 4.0; } // A_f
};

// Fibre/matrix interface (bridging.md section 2, table by V_f).
struct Interface {
    double frictional_bond = 0.0; // tau_0 [Pa]
    double chemical_bond = 0.0;   // G_d [J/m^2]
    double snubbing = 0.0;        // f
    double slip_hardening = 0.0;  // beta
};

// Which full-debonding slip delta_0 the law uses (bridging.md section 2).
enum class Delta0Form {
    source_study, // 2 tau_0 L_e^2 (1 + eta) / (E_f d_f): the default
    yang2008,     // the above + sqrt(8 G_d L_e^2 (1 + eta) / (E_f d_f))
};

struct Material {
    FibreParams fibre;
    Interface interface;
    double volume_fraction = 0.02; // V_f
    double matrix_modulus = 20e9;  // E_m
    Delta0Form delta0_form = Delta0Form::source_study;

    // eta = V_f E_f / (V_m E_m), V_m = 1 - V_f.
    double eta() const {
        return volume_fraction * fibre.modulus / ((1.0 - volume_fraction) * matrix_modulus);
    }
};

// The tabulated interface for V_f = 0.1 %, 0.5 % or 2 % (matched to 1e-9); nullopt otherwise.
std::optional<Interface> tabulated_interface(double volume_fraction);

// The Yang et al. (2008) material at a tabulated V_f; throws InputError for other V_f.
Material yang2008_material(double volume_fraction);

} // namespace ecc::bridging
