#include "analysis/sections_report.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"

namespace ecc::analysis {

namespace {

double as_value(std::size_t count) {
    return static_cast<double>(count);
}

CsvTable sections_table(const SpecimenSections& result) {
    CsvTable table({"section", "x_m", "crossings", "theoretical_crossings", "orientation_factor",
                    "peak_stress_Pa", "delta_at_peak_m"});
    for (std::size_t i = 0; i < result.sections.size(); ++i) {
        const SectionResult& s = result.sections[i];
        table.add_row({as_value(i), s.x, as_value(s.count()), s.theoretical_count,
                       s.orientation_factor, s.peak.stress, s.peak.opening});
    }
    return table;
}

// sigma_i(delta) of every section side by side (wide: the openings are shared).
CsvTable section_curves_table(const SpecimenSections& result) {
    std::vector<std::string> columns{"delta_m"};
    for (std::size_t i = 0; i < result.sections.size(); ++i) {
        if (result.sections[i].stress.size() != result.openings.size()) {
            throw std::invalid_argument(
                fmt::format("write_sections_report: section {} has no sigma(delta) curve", i));
        }
        columns.push_back(fmt::format("section_{}_sigma_Pa", i));
    }
    CsvTable table(std::move(columns));
    std::vector<double> row(table.columns().size());
    for (std::size_t k = 0; k < result.openings.size(); ++k) {
        row[0] = result.openings[k];
        for (std::size_t i = 0; i < result.sections.size(); ++i) {
            row[i + 1] = result.sections[i].stress[k];
        }
        table.add_row(row);
    }
    return table;
}

CsvTable angle_histograms_table(const SpecimenSections& result, int bins) {
    std::vector<std::string> columns{"bin_lo_deg", "bin_hi_deg"};
    for (std::size_t i = 0; i < result.sections.size(); ++i) {
        columns.push_back(fmt::format("section_{}_count", i));
    }
    CsvTable table(std::move(columns));
    std::vector<double> row(table.columns().size());
    for (int b = 0; b < bins; ++b) {
        row[0] = 90.0 * b / bins;
        row[1] = 90.0 * (b + 1) / bins;
        for (std::size_t i = 0; i < result.sections.size(); ++i) {
            row[i + 2] = as_value(result.sections[i].histogram.at(static_cast<std::size_t>(b)));
        }
        table.add_row(row);
    }
    return table;
}

CsvTable layers_table(const SpecimenSections& result) {
    CsvTable table({"z_lo_m", "z_hi_m", "fibre_ratio"});
    for (const FibreLayer& layer : result.layers) {
        table.add_row({layer.z_lo, layer.z_hi, layer.fibre_ratio});
    }
    return table;
}

CsvTable fibres_table(const SpecimenSections& result) {
    CsvTable table({"fibre", "bending_ratio", "end_to_end_ratio"});
    for (std::size_t f = 0; f < result.shapes.per_fibre.size(); ++f) {
        const FibreShape& shape = result.shapes.per_fibre[f];
        table.add_row({as_value(f), shape.bending_ratio, shape.end_to_end_ratio});
    }
    return table;
}

// theta averaged over the sections some fibre crosses (0 if none is crossed).
double mean_orientation_factor(const SpecimenSections& result) {
    double sum = 0.0;
    std::size_t crossed = 0;
    for (const SectionResult& s : result.sections) {
        if (s.count() > 0) {
            sum += s.orientation_factor;
            ++crossed;
        }
    }
    return crossed > 0 ? sum / as_value(crossed) : 0.0;
}

nlohmann::json inputs_json(const SectionsReportInputs& inputs, const SpecimenSections& result) {
    const SectionsOptions& o = inputs.options;
    const bridging::Material& m = o.material;
    return {{"box",
             {{"x_min_m", inputs.box.lo.x()},
              {"x_max_m", inputs.box.hi.x()},
              {"y_min_m", inputs.box.lo.y()},
              {"y_max_m", inputs.box.hi.y()},
              {"z_min_m", inputs.box.lo.z()},
              {"z_max_m", inputs.box.hi.z()}}},
            {"section_spacing_m", o.section_spacing},
            {"layer_spacing_m", o.layer_spacing},
            {"histogram_bins", o.histogram_bins},
            {"fibres_per_crossing", o.fibres_per_crossing
                                        ? nlohmann::json("fixed")
                                        : nlohmann::json("real fibres / simulated fibres")},
            {"vf", m.volume_fraction},
            {"fibre_length_m", m.fibre.length},
            {"fibre_diameter_m", m.fibre.diameter},
            {"delta0_form",
             m.delta0_form == bridging::Delta0Form::source_study ? "source_study" : "yang2008"},
            {"delta_max_m", result.openings.empty() ? 0.0 : result.openings.back()},
            {"delta_points", result.openings.size()},
            {"table_angle_step_deg", o.table_angle_step * 180.0 / std::numbers::pi},
            {"embedment_cells", o.embedment_cells},
            {"source", inputs.source}};
}

nlohmann::json summary_json(const SpecimenSections& result, const SectionsReportInputs& inputs) {
    nlohmann::json sections = nlohmann::json::array();
    double peak_sum = 0.0;
    for (const SectionResult& s : result.sections) {
        sections.push_back({{"x_m", s.x},
                            {"crossings", s.count()},
                            {"theoretical_crossings", s.theoretical_count},
                            {"orientation_factor", s.orientation_factor},
                            {"peak_stress_Pa", s.peak.stress},
                            {"delta_at_peak_m", s.peak.opening}});
        peak_sum += s.peak.stress;
    }
    const auto by_peak = [](const SectionResult& a, const SectionResult& b) {
        return a.peak.stress < b.peak.stress;
    };
    const auto [weakest, strongest] =
        std::minmax_element(result.sections.begin(), result.sections.end(), by_peak);
    const bool any = !result.sections.empty();
    return {{"status", "ok"},
            {"section_count", result.sections.size()},
            {"fibre_count", result.shapes.per_fibre.size()},
            {"fibres_per_crossing", result.fibres_per_crossing},
            {"mean_peak_stress_Pa", any ? peak_sum / as_value(result.sections.size()) : 0.0},
            {"min_peak_stress_Pa", any ? weakest->peak.stress : 0.0},
            {"max_peak_stress_Pa", any ? strongest->peak.stress : 0.0},
            {"weakest_section_x_m", any ? weakest->x : 0.0},
            {"mean_orientation_factor", mean_orientation_factor(result)},
            {"mean_bending_ratio", result.shapes.mean_bending_ratio},
            {"mean_end_to_end_ratio", result.shapes.mean_end_to_end_ratio},
            {"sections", sections},
            {"inputs", inputs_json(inputs, result)}};
}

} // namespace

void write_sections_report(const std::filesystem::path& dir, const SpecimenSections& result,
                           const SectionsReportInputs& inputs) {
    // Build everything first, so that a bad result writes nothing.
    const CsvTable curves = section_curves_table(result);
    const CsvTable histograms = angle_histograms_table(result, inputs.options.histogram_bins);
    const std::string summary = summary_json(result, inputs).dump(2) + "\n";
    create_output_directory(dir);
    sections_table(result).write(dir / sections_csv);
    curves.write(dir / section_curves_csv);
    histograms.write(dir / angle_histograms_csv);
    layers_table(result).write(dir / layers_csv);
    fibres_table(result).write(dir / fibres_csv);
    write_file_atomically(dir / sections_summary_json, summary);
}

} // namespace ecc::analysis
