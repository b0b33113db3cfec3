#pragma once
// Sections analysis of a frozen specimen (bridging.md sections 1 and 3): for every vertical
// section the crossings, orientation factor, simulated and theoretical fibre counts, angle
// histogram and bridging curve sigma_i(delta); the horizontal layers' fibre ratios; and each
// fibre's bending and end-to-end ratios.
#include <cstddef>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "analysis/fibre_chain.hpp"
#include "analysis/fibre_layers.hpp"
#include "analysis/fibre_shape.hpp"
#include "bridging/material.hpp"
#include "bridging/population.hpp"

namespace ecc::analysis {

struct SectionsOptions {
    double section_spacing = 2e-3; // s_x
    double layer_spacing = 4e-3;   // s_z
    int histogram_bins = 18;       // 5 deg bins over 0-90 deg
    // Fixed N_rep (the source study used 6,000); by default (real fibres in the specimen) /
    // (simulated fibres).
    std::optional<double> fibres_per_crossing;
    bridging::Material material = bridging::yang2008_material(0.02);
    std::vector<double> openings = bridging::default_openings();
    // Angle grid of the mean-over-L_s table (section_law.hpp) and its L_s cells.
    double table_angle_step = 0.5 * std::numbers::pi / 180.0;
    int embedment_cells = bridging::Quadrature{}.embedment_cells;
};

struct SectionResult {
    double x = 0.0;
    std::vector<double> angles; // alpha_ij [rad]
    double orientation_factor = 0.0;
    // n_f,i = R_f theta_i (A / A_f) V_f, with R_f the specimen's mean bending ratio (the
    // fibres' contour length per initial length: a longer contour crosses planes more often).
    double theoretical_count = 0.0;
    std::vector<std::size_t> histogram;
    std::vector<double> stress; // sigma_i at each opening of SpecimenSections::openings [Pa]
    bridging::Peak peak;

    std::size_t count() const { return angles.size(); } // n_i
};

struct SpecimenSections {
    std::vector<double> openings; // delta [m]
    std::vector<SectionResult> sections;
    std::vector<FibreLayer> layers;
    FibreShapes shapes;
    double fibres_per_crossing = 0.0; // N_rep used
};

// Geometry only (crossings, orientation, counts, histograms, layers, shapes): no curves.
SpecimenSections analyse_geometry(std::span<const FibreChain> fibres, const SpecimenBox& box,
                                  const SectionsOptions& options);

// Geometry and every section's sigma_i(delta) with its peak.
SpecimenSections analyse_sections(std::span<const FibreChain> fibres, const SpecimenBox& box,
                                  const SectionsOptions& options);

} // namespace ecc::analysis
