#pragma once
// `ecc_engine analyse RUN_DIR`: the sections analysis of bridging.md sections 1 and 3 on the
// last snapshot of a run (its snapshots.pvd), written by analysis/sections_report.hpp into
// <out_dir> (default RUN_DIR/analysis) with PNG plots.
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

#include "analysis/fibre_chain.hpp"
#include "analysis/sections.hpp"
#include "analysis/sections_report.hpp"

namespace ecc {

struct AnalyseCommandOptions {
    std::filesystem::path run_dir;
    // Required for now: the casting cases will pass their mould box directly later.
    std::optional<analysis::SpecimenBox> box;
    double fibre_length = 0.012; // initial (straight) length of every simulated fibre [m]
    double vf = 0.02;
    double section_spacing = 2e-3;
    double layer_spacing = 4e-3;
    std::filesystem::path out_dir; // empty: run_dir / "analysis"
};

// Parses "xmin:xmax,ymin:ymax,zmin:zmax" in metres; throws InputError naming --box.
analysis::SpecimenBox parse_specimen_box(std::string_view text);

// The analysis of `fibres` in inputs.box and its report with PNG plots, written into
// out_dir (what the command does after reading the snapshot; the casting cases call it on
// their final state). Returns the result.
analysis::SpecimenSections analyse_and_report_sections(std::span<const analysis::FibreChain> fibres,
                                                       const analysis::SectionsReportInputs& inputs,
                                                       const std::filesystem::path& out_dir);

// Reads the run's last snapshot, analyses it and writes the report. Throws InputError
// (naming the option or path) for bad input before anything is written, OutputError when a
// file cannot be written. Returns 0.
int run_analyse_command(const AnalyseCommandOptions& opts);

} // namespace ecc
