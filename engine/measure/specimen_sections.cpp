#include "measure/specimen_sections.hpp"

#include <algorithm>
#include <limits>

#include "fibres/fibre_statistics.hpp"
#include "io/plots.hpp"

namespace ecc {

std::vector<analysis::FibreChain> specimen_fibres(const Particles& p,
                                                  const analysis::SpecimenBox& box) {
    return analysis::chains_inside(fibre_chains(p).chains, box, p.dimension());
}

analysis::SpecimenSections analyse_and_report_sections(std::span<const analysis::FibreChain> fibres,
                                                       const analysis::SectionsReportInputs& inputs,
                                                       const std::filesystem::path& out_dir) {
    analysis::SpecimenSections result =
        analysis::analyse_sections(fibres, inputs.box, inputs.options);
    analysis::write_sections_report(out_dir, result, inputs);
    draw_plots("plot_sections.py", out_dir);
    return result;
}

void analyse_specimen(const Particles& p, const analysis::SectionsReportInputs& inputs,
                      const std::filesystem::path& out_dir, RunSummary& summary) {
    const std::vector<analysis::FibreChain> fibres = specimen_fibres(p, inputs.box);
    summary.indices["sections_fibres"] = static_cast<double>(fibres.size());
    if (fibres.empty()) {
        for (const char* index : {"sections_orientation_factor_mean",
                                  "sections_peak_stress_mean_Pa", "sections_peak_stress_min_Pa"}) {
            summary.not_measured(index, "no fibre in the specimen");
        }
        return;
    }
    const analysis::SpecimenSections result = analyse_and_report_sections(fibres, inputs, out_dir);
    double theta = 0, peak = 0, weakest = std::numeric_limits<double>::infinity();
    std::size_t crossed = 0;
    for (const analysis::SectionResult& section : result.sections) {
        if (section.count() > 0) {
            theta += section.orientation_factor;
            ++crossed;
        }
        peak += section.peak.stress;
        weakest = std::min(weakest, section.peak.stress);
    }
    if (crossed > 0) {
        summary.indices["sections_orientation_factor_mean"] = theta / static_cast<double>(crossed);
    } else {
        summary.not_measured("sections_orientation_factor_mean",
                             "no fibre crosses a section of the specimen");
    }
    if (!result.sections.empty()) {
        summary.indices["sections_peak_stress_mean_Pa"] =
            peak / static_cast<double>(result.sections.size());
        summary.indices["sections_peak_stress_min_Pa"] = weakest;
    } else {
        for (const char* index : {"sections_peak_stress_mean_Pa", "sections_peak_stress_min_Pa"}) {
            summary.not_measured(index, "the specimen has no section");
        }
    }
}

} // namespace ecc
