#pragma once
// The sections analysis (bridging.md sections 1 and 3) written into a directory: one CSV per
// quantity and a summary.json. Column and key names carry their units.
//
//   sections.csv          one row per section: section, x_m, crossings (n_i),
//                         theoretical_crossings (n_f,i), orientation_factor (theta_i),
//                         peak_stress_Pa, delta_at_peak_m
//   section_curves.csv    sigma_i(delta), wide: delta_m, then one column section_<i>_sigma_Pa per
//                         section (i = the `section` column of sections.csv)
//   angle_histograms.csv  crossing angles alpha_ij, wide: bin_lo_deg, bin_hi_deg, then one
//                         column section_<i>_count per section
//   layers.csv            one row per horizontal layer: z_lo_m, z_hi_m, fibre_ratio
//   fibres.csv            one row per fibre: fibre, bending_ratio, end_to_end_ratio
//   summary.json          counts, N_rep, mean/min/max peak stress, mean orientation factor
//                         (over the sections some fibre crosses), mean R_f and end-to-end
//                         ratio, per-section values, and the inputs
#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

#include "analysis/sections.hpp"

namespace ecc::analysis {

inline constexpr std::string_view sections_csv = "sections.csv";
inline constexpr std::string_view section_curves_csv = "section_curves.csv";
inline constexpr std::string_view angle_histograms_csv = "angle_histograms.csv";
inline constexpr std::string_view layers_csv = "layers.csv";
inline constexpr std::string_view fibres_csv = "fibres.csv";
inline constexpr std::string_view sections_summary_json = "summary.json";

struct SectionsReportInputs {
    SpecimenBox box;
    SectionsOptions options;
    nlohmann::json source = nlohmann::json::object(); // where the fibres came from
};

// Creates the directory and writes every file atomically; throws OutputError naming a path
// that cannot be written, std::invalid_argument if a section has no sigma_i(delta) (the
// result of analyse_geometry rather than analyse_sections).
void write_sections_report(const std::filesystem::path& dir, const SpecimenSections& result,
                           const SectionsReportInputs& inputs);

} // namespace ecc::analysis
