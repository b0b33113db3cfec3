#pragma once
// `ecc_engine analyse RUN_DIR`: the sections analysis of bridging.md sections 1 and 3 on the
// fibres wholly inside a specimen box in the last snapshot of a run (its snapshots.pvd),
// written by analysis/sections_report.hpp into <out_dir> (default RUN_DIR/analysis) with
// PNG plots. Without --box the run must be one of a casting case (its config.toml): the
// case's own specimen and keys are used, as the case does at the end of its run; options
// given override them.
#include <filesystem>
#include <optional>
#include <string_view>

#include "analysis/fibre_chain.hpp"
#include "analysis/sections.hpp"
#include "analysis/sections_report.hpp"

namespace ecc {

// Each unset value comes from the run's casting case, else the default noted.
struct AnalyseCommandOptions {
    std::filesystem::path run_dir;
    std::optional<analysis::SpecimenBox> box; // required unless RUN_DIR is a casting run
    std::optional<double> fibre_length;       // initial (straight) fibre length [m] (0.012)
    std::optional<double> vf;                 // fibre volume fraction (0.02)
    std::optional<double> section_spacing;    // s_x [m] (0.002)
    std::optional<double> layer_spacing;      // s_z [m] (0.004)
    std::filesystem::path out_dir;            // empty: run_dir / "analysis"
};

// Parses "xmin:xmax,ymin:ymax,zmin:zmax" in metres; throws InputError naming --box.
analysis::SpecimenBox parse_specimen_box(std::string_view text);

// Reads the run's last snapshot, analyses it and writes the report. Throws InputError
// (naming the option or path) for bad input before anything is written, OutputError when a
// file cannot be written. Returns 0.
int run_analyse_command(const AnalyseCommandOptions& opts);

} // namespace ecc
