#include "app/analyse_command.hpp"

#include <charconv>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/sections.hpp"
#include "analysis/sections_report.hpp"
#include "app/case_registry.hpp"
#include "bridging/material.hpp"
#include "config/config.hpp"
#include "core/error.hpp"
#include "io/plots.hpp"
#include "io/vtu_reader.hpp"
#include "measure/specimen_sections.hpp"

namespace ecc {

namespace {

[[noreturn]] void bad_box(std::string_view whole) {
    throw InputError(
        fmt::format("--box: '{}' is not xmin:xmax,ymin:ymax,zmin:zmax in metres", whole));
}

double parse_metres(std::string_view text, std::string_view whole) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
        bad_box(whole);
    }
    return value;
}

// The values given on the command line, each on its own (before any case's are known).
void check_given_options(const AnalyseCommandOptions& opts) {
    if (opts.box) {
        for (int d = 0; d < 3; ++d) {
            if (!(opts.box->lo[d] < opts.box->hi[d])) {
                throw InputError(fmt::format("--box: the {} range {}:{} is empty (need min < max)",
                                             "xyz"[d], opts.box->lo[d], opts.box->hi[d]));
            }
        }
    }
    if (opts.fibre_length && !(*opts.fibre_length > 0.0)) {
        throw InputError(fmt::format("--fibre-length: {} is not a length > 0", *opts.fibre_length));
    }
    if (opts.vf && !bridging::tabulated_interface(*opts.vf)) {
        throw InputError(
            fmt::format("--vf: {} has no tabulated interface (0.001, 0.005, 0.02)", *opts.vf));
    }
    if (opts.section_spacing && !(*opts.section_spacing > 0.0)) {
        throw InputError(
            fmt::format("--section-spacing: {} is not a spacing > 0", *opts.section_spacing));
    }
    if (opts.layer_spacing && !(*opts.layer_spacing > 0.0)) {
        throw InputError(
            fmt::format("--layer-spacing: {} is not a spacing > 0", *opts.layer_spacing));
    }
}

// The casting case's own analysis of the run in run_dir, from its config.toml; none when
// run_dir holds no run of a casting case.
std::optional<SpecimenAnalysis> casting_run_analysis(const std::filesystem::path& run_dir) {
    const std::filesystem::path file = run_dir / "config.toml";
    if (!std::filesystem::is_regular_file(file)) {
        return std::nullopt;
    }
    const std::optional<std::string> name = Config::case_name_in_file(file);
    const CaseDefinition* definition = name ? CaseRegistry::instance().find(*name) : nullptr;
    if (definition == nullptr || !definition->specimen_analysis) {
        return std::nullopt;
    }
    Config config(*name, definition->parameters());
    config.apply_file(file);
    return definition->specimen_analysis(config);
}

// The run's casting case's analysis (else the defaults, the box required), with each value
// given on the command line over it.
SpecimenAnalysis planned_analysis(const AnalyseCommandOptions& opts) {
    std::optional<SpecimenAnalysis> casting = casting_run_analysis(opts.run_dir);
    if (!casting && !opts.box) {
        throw InputError(fmt::format("--box: the specimen box is required: {} names no casting "
                                     "case whose mould would give it",
                                     (opts.run_dir / "config.toml").string()));
    }
    SpecimenAnalysis a;
    a.fibre_length = 0.012;
    if (casting) {
        a = *casting;
    }
    if (opts.box) {
        a.inputs.box = *opts.box;
    }
    a.fibre_length = opts.fibre_length.value_or(a.fibre_length);
    if (opts.vf) {
        a.inputs.options.material = bridging::yang2008_material(*opts.vf);
    }
    a.inputs.options.section_spacing =
        opts.section_spacing.value_or(a.inputs.options.section_spacing);
    a.inputs.options.layer_spacing = opts.layer_spacing.value_or(a.inputs.options.layer_spacing);
    const double length = a.inputs.box.hi.x() - a.inputs.box.lo.x();
    if (!(a.inputs.options.section_spacing <= length)) {
        throw InputError(fmt::format("{}: {} m is longer than the specimen box ({} m)",
                                     opts.section_spacing ? "--section-spacing"
                                     : casting            ? "section_spacing (config.toml)"
                                                          : "--section-spacing (default)",
                                     a.inputs.options.section_spacing, length));
    }
    return a;
}

std::filesystem::path last_snapshot_of(const std::filesystem::path& run_dir) {
    if (!std::filesystem::is_directory(run_dir)) {
        throw InputError(fmt::format("RUN_DIR: '{}' is not a directory", run_dir.string()));
    }
    const std::filesystem::path index = run_dir / "snapshots.pvd";
    if (!std::filesystem::is_regular_file(index)) {
        throw InputError(
            fmt::format("{}: no snapshot index (is RUN_DIR a run directory?)", index.string()));
    }
    return last_pvd_snapshot(index);
}

// One chain per polyline cell, its points in cell order (vtu_writer.hpp draws each fibre as
// one polyline). Every point of a polyline must carry the same fibre_id, and no fibre may be
// split over several polylines (the writer's fallback for links that are not one chain).
std::vector<analysis::FibreChain> fibre_chains(const VtuContents& vtu, double initial_length,
                                               const std::string& source) {
    const VtuPointArray* ids_array = vtu.find("fibre_id");
    const auto* ids =
        ids_array == nullptr ? nullptr : std::get_if<std::vector<std::int32_t>>(&ids_array->values);
    if (ids == nullptr || ids_array->components != 1) {
        throw InputError(fmt::format("{}: no Int32 point array 'fibre_id'", source));
    }
    std::map<std::int32_t, std::size_t> seen; // fibre_id -> polyline cell
    std::vector<analysis::FibreChain> chains;
    std::int64_t begin = 0;
    for (std::size_t cell = 0; cell < vtu.cells.types.size(); ++cell) {
        const std::int64_t end = vtu.cells.offsets[cell];
        if (vtu.cells.types[cell] == vtk_poly_line_cell) {
            analysis::FibreChain chain;
            chain.initial_length = initial_length;
            const auto first = static_cast<std::size_t>(vtu.cells.connectivity[begin]);
            const std::int32_t id = (*ids)[first];
            for (std::int64_t k = begin; k < end; ++k) {
                const auto p = static_cast<std::size_t>(vtu.cells.connectivity[k]);
                if ((*ids)[p] != id || id < 0) {
                    throw InputError(
                        fmt::format("{}: polyline cell {} is not one fibre (fibre_id {} and {})",
                                    source, cell, id, (*ids)[p]));
                }
                chain.points.emplace_back(vtu.points[3 * p], vtu.points[3 * p + 1],
                                          vtu.points[3 * p + 2]);
            }
            if (!seen.emplace(id, cell).second) {
                throw InputError(fmt::format(
                    "{}: fibre {} is drawn as several polylines (its links are not one chain)",
                    source, id));
            }
            chains.push_back(std::move(chain));
        }
        begin = end;
    }
    if (chains.empty()) {
        throw InputError(fmt::format("{}: no fibres in the snapshot (no polyline cells)", source));
    }
    return chains;
}

} // namespace

analysis::SpecimenBox parse_specimen_box(std::string_view text) {
    analysis::SpecimenBox box;
    std::string_view rest = text;
    for (int d = 0; d < 3; ++d) {
        const std::size_t comma = rest.find(',');
        if ((d < 2) == (comma == std::string_view::npos)) {
            bad_box(text);
        }
        const std::string_view range = rest.substr(0, comma);
        const std::size_t colon = range.find(':');
        if (colon == std::string_view::npos) {
            bad_box(text);
        }
        box.lo[d] = parse_metres(range.substr(0, colon), text);
        box.hi[d] = parse_metres(range.substr(colon + 1), text);
        rest = d < 2 ? rest.substr(comma + 1) : std::string_view{};
    }
    return box;
}

int run_analyse_command(const AnalyseCommandOptions& opts) {
    check_given_options(opts);
    const std::filesystem::path snapshot = last_snapshot_of(opts.run_dir);
    SpecimenAnalysis plan = planned_analysis(opts);
    const std::vector<analysis::FibreChain> fibres = analysis::chains_inside(
        fibre_chains(read_vtu(snapshot), plan.fibre_length, snapshot.string()), plan.inputs.box,
        plan.dimension);
    if (fibres.empty()) {
        const analysis::SpecimenBox& box = plan.inputs.box;
        throw InputError(fmt::format("{}: no fibre lies wholly inside the specimen box "
                                     "{}:{},{}:{},{}:{}",
                                     snapshot.string(), box.lo.x(), box.hi.x(), box.lo.y(),
                                     box.hi.y(), box.lo.z(), box.hi.z()));
    }
    plan.inputs.source["run_dir"] = opts.run_dir.string();
    plan.inputs.source["snapshot"] = snapshot.lexically_relative(opts.run_dir).generic_string();
    plan.inputs.source["initial_fibre_length_m"] = plan.fibre_length;
    analyse_and_report_sections(fibres, plan.inputs,
                                opts.out_dir.empty() ? opts.run_dir / "analysis" : opts.out_dir);
    return 0;
}

} // namespace ecc
