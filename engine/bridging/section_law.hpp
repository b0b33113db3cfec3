#pragma once
// Section population (bridging.md section 3): each simulated crossing j of section i stands
// for N_rep real fibres at its angle alpha_ij with L_s uniform on [0, L_f/2]:
//     sigma_i(delta) = N_rep * sum_j mean_over_Ls( F(delta; alpha_ij, L_s) ) / A.
// Crossing angles are arbitrary, so the mean over L_s is tabulated once on an even angle
// grid over [0, pi/2] and interpolated linearly in angle between grid nodes.
#include <cstddef>
#include <span>
#include <vector>

#include "bridging/material.hpp"

namespace ecc::bridging {

class EmbeddedMeanTable {
public:
    // angle_step is rounded so that the grid fits [0, pi/2] exactly.
    EmbeddedMeanTable(const Material& material, std::span<const double> openings, double angle_step,
                      int embedment_cells);

    const std::vector<double>& openings() const { return openings_; }
    // Adds weight * mean_over_Ls(F(delta; theta, L_s)) to `sum` (one value per opening).
    void accumulate(double theta, double weight, std::span<double> sum) const;

private:
    std::vector<double> openings_;
    double step_ = 0.0;
    std::vector<std::vector<double>> mean_force_; // per angle node, per opening [N]
};

// Default N_rep = (real fibres in the specimen) / (simulated fibres)
//               = (V_f V_specimen / (A_f L_f)) / N_fibres.
double fibres_per_crossing(const Material& material, double specimen_volume,
                           std::size_t simulated_fibres);

// sigma_i(delta) [Pa] for the crossing angles of one section of area A.
std::vector<double> section_stress(const EmbeddedMeanTable& table,
                                   std::span<const double> crossing_angles,
                                   double fibres_per_crossing, double area);

} // namespace ecc::bridging
