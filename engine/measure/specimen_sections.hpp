#pragma once
// The casting cases' hand-over to the hardened state (cases.md, "Casting into beam
// moulds"; bridging.md sections 1 and 3): when the flow has stopped, the fibres wholly
// inside the specimen box go through the sections analysis, whose report (with its plots)
// is written into a directory, and the run's summary gets its headline figures.
#include <filesystem>
#include <span>
#include <vector>

#include "analysis/sections_report.hpp"
#include "io/run_summary.hpp"
#include "particles/particles.hpp"

namespace ecc {

// The fibres (as chains in link order) with every particle inside the box. 2D particles
// (x, z) become (x, mid-y of the box, z): the analysis's vertical axis is z.
std::vector<analysis::FibreChain> specimen_fibres(const Particles& p,
                                                  const analysis::SpecimenBox& box);

// The analysis of `fibres` in inputs.box and its report with PNG plots, written into
// out_dir (what `ecc_engine analyse` does after reading the snapshot, and
// analyse_specimen below on a casting's final state). Returns the result.
analysis::SpecimenSections analyse_and_report_sections(std::span<const analysis::FibreChain> fibres,
                                                       const analysis::SectionsReportInputs& inputs,
                                                       const std::filesystem::path& out_dir);

// Analyses the specimen's fibres and writes the report into out_dir. Indices:
// sections_fibres (the fibres analysed; with none, nothing else is done),
// sections_orientation_factor_mean (over the sections some fibre crosses),
// sections_peak_stress_mean_Pa and sections_peak_stress_min_Pa (over all sections).
void analyse_specimen(const Particles& p, const analysis::SectionsReportInputs& inputs,
                      const std::filesystem::path& out_dir, RunSummary& summary);

} // namespace ecc
