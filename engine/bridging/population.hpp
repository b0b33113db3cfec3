#pragma once
// Random population of fibres: the material law sigma(delta) (bridging.md section 3),
//     sigma(delta) = (4 V_f / (pi d_f^2)) * average over theta and L_s of F(delta; theta, L_s),
// L_s uniform on [0, L_f/2], theta by an AngleDensity on a range. Both averages use the
// midpoint rule on equal cells; a theta cell's weight is the density integrated over it.
#include <cstddef>
#include <span>
#include <vector>

#include "bridging/angle_density.hpp"
#include "bridging/material.hpp"

namespace ecc::bridging {

struct Quadrature {
    // Defaults (1 deg cells on 0-90 deg, L_f/128 cells): halving both steps moves the 2 %
    // peak by ~0.1 %, well inside the 0.5 % bridging.md asks (tests/bridging).
    int angle_cells = 90;
    int embedment_cells = 64;
};

struct BridgingCurve {
    std::vector<double> opening; // delta [m]
    std::vector<double> stress;  // sigma [Pa]
    double peak_stress = 0.0;
    double opening_at_peak = 0.0;
};

// Openings 0, h, 2h, ..., max_opening (points >= 2).
std::vector<double> uniform_openings(double max_opening, std::size_t points);

// Default opening grid of the material law: 0 to 2.5 mm in 1 um steps.
std::vector<double> default_openings();

struct Peak {
    double stress = 0.0;
    double opening = 0.0;
};

// The first maximum of a sampled curve (0, 0 for an empty one).
Peak curve_peak(std::span<const double> openings, std::span<const double> stress);

// Mean of F(delta; theta, L_s) over L_s uniform on [0, L_f/2] (midpoint rule), in N.
std::vector<double> mean_over_embedment(const Material& material, double theta, int embedment_cells,
                                        std::span<const double> openings);

BridgingCurve random_population_law(const Material& material, AngleDensity density,
                                    AngleRange range, const Quadrature& quadrature,
                                    std::span<const double> openings);

} // namespace ecc::bridging
