#include "analysis/sections.hpp"

#include "analysis/section_crossings.hpp"
#include "bridging/section_law.hpp"

namespace ecc::analysis {

SpecimenSections analyse_geometry(std::span<const FibreChain> fibres, const SpecimenBox& box,
                                  const SectionsOptions& options) {
    SpecimenSections result;
    result.openings = options.openings;
    result.shapes = fibre_shapes(fibres);
    result.layers = fibre_layers(fibres, box.lo.z(), box.hi.z(), options.layer_spacing);
    result.fibres_per_crossing = options.fibres_per_crossing.value_or(
        bridging::fibres_per_crossing(options.material, box.volume(), fibres.size()));
    const double area = box.cross_section_area();
    const double fibres_per_unit_orientation = result.shapes.mean_bending_ratio * area /
                                               options.material.fibre.area() *
                                               options.material.volume_fraction;
    for (const double x : section_positions(box.lo.x(), box.hi.x(), options.section_spacing)) {
        SectionResult section;
        section.x = x;
        section.angles = crossing_angles(fibres, x);
        section.orientation_factor = orientation_factor(section.angles);
        section.theoretical_count = fibres_per_unit_orientation * section.orientation_factor;
        section.histogram = angle_histogram(section.angles, options.histogram_bins);
        result.sections.push_back(std::move(section));
    }
    return result;
}

SpecimenSections analyse_sections(std::span<const FibreChain> fibres, const SpecimenBox& box,
                                  const SectionsOptions& options) {
    SpecimenSections result = analyse_geometry(fibres, box, options);
    const bridging::EmbeddedMeanTable table(options.material, options.openings,
                                            options.table_angle_step, options.embedment_cells);
    for (SectionResult& section : result.sections) {
        section.stress = bridging::section_stress(table, section.angles, result.fibres_per_crossing,
                                                  box.cross_section_area());
        section.peak = bridging::curve_peak(result.openings, section.stress);
    }
    return result;
}

} // namespace ecc::analysis
