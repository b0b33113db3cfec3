#include "app/bridging_command.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bridging/material.hpp"
#include "bridging/population.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/plots.hpp"

namespace ecc {

namespace {

double parse_degrees(std::string_view text, std::string_view whole) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
        throw InputError(fmt::format("--angles: '{}' is not MIN:MAX in degrees", whole));
    }
    return value;
}

bridging::Material material_from(const BridgingCommandOptions& opts) {
    if (!(opts.vf > 0.0 && opts.vf < 1.0)) {
        throw InputError(fmt::format("--vf: {} is not a volume fraction in (0, 1)", opts.vf));
    }
    const std::optional<bridging::Interface> table = bridging::tabulated_interface(opts.vf);
    const bool all_given =
        opts.tau0_Pa && opts.G_d_J_per_m2 && opts.snubbing && opts.slip_hardening;
    if (!table && !all_given) {
        throw InputError(fmt::format(
            "--vf: {} has no tabulated interface (0.001, 0.005, 0.02); give tau_0, G_d, "
            "snubbing and slip hardening",
            opts.vf));
    }
    bridging::Material material;
    material.volume_fraction = opts.vf;
    material.interface = table.value_or(bridging::Interface{});
    material.interface.frictional_bond = opts.tau0_Pa.value_or(material.interface.frictional_bond);
    material.interface.chemical_bond = opts.G_d_J_per_m2.value_or(material.interface.chemical_bond);
    material.interface.snubbing = opts.snubbing.value_or(material.interface.snubbing);
    material.interface.slip_hardening =
        opts.slip_hardening.value_or(material.interface.slip_hardening);
    const bridging::Interface& i = material.interface;
    // Each named by its own option (a tabulated value is in range).
    if (!(i.frictional_bond > 0.0) || !std::isfinite(i.frictional_bond)) {
        throw InputError(
            fmt::format("--tau0: {} Pa is not a bond strength > 0", i.frictional_bond));
    }
    if (!(i.chemical_bond >= 0.0) || !std::isfinite(i.chemical_bond)) {
        throw InputError(fmt::format("--gd: {} J/m^2 is not an energy >= 0", i.chemical_bond));
    }
    if (!(i.snubbing >= 0.0) || !std::isfinite(i.snubbing)) {
        throw InputError(fmt::format("--snubbing: {} is not a coefficient >= 0", i.snubbing));
    }
    if (!(i.slip_hardening >= 0.0) || !std::isfinite(i.slip_hardening)) {
        throw InputError(
            fmt::format("--slip-hardening: {} is not a coefficient >= 0", i.slip_hardening));
    }
    return material;
}

bridging::AngleDensity density_from(const std::string& dist) {
    if (dist == "uniform") {
        return bridging::AngleDensity::uniform;
    }
    if (dist == "sin") {
        return bridging::AngleDensity::sine;
    }
    throw InputError(fmt::format("--dist: '{}' is not one of uniform, sin", dist));
}

bridging::AngleRange range_from(const BridgingCommandOptions& opts) {
    const double lo = opts.theta_min_deg;
    const double hi = opts.theta_max_deg;
    if (!(lo >= 0.0 && hi <= 90.0 && lo < hi)) {
        throw InputError(
            fmt::format("--angles: {}:{} must satisfy 0 <= min < max <= 90 (degrees)", lo, hi));
    }
    constexpr double rad = std::numbers::pi / 180.0;
    return {lo * rad, hi * rad};
}

} // namespace

AngleRangeDeg parse_angle_range(std::string_view text) {
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos) {
        throw InputError(fmt::format("--angles: '{}' is not MIN:MAX in degrees", text));
    }
    return {parse_degrees(text.substr(0, colon), text),
            parse_degrees(text.substr(colon + 1), text)};
}

int run_bridging_command(const BridgingCommandOptions& opts) {
    const bridging::Material material = material_from(opts);
    const bridging::AngleDensity density = density_from(opts.dist);
    const bridging::AngleRange range = range_from(opts);
    if (opts.out_dir.empty()) {
        throw InputError("--out: an output directory is required");
    }
    const bridging::Quadrature quadrature;
    const std::vector<double> openings = bridging::default_openings();
    const bridging::BridgingCurve curve =
        bridging::random_population_law(material, density, range, quadrature, openings);

    std::string csv = "delta_m,sigma_Pa\n";
    for (std::size_t k = 0; k < curve.opening.size(); ++k) {
        csv += fmt::format("{},{}\n", curve.opening[k], curve.stress[k]);
    }
    const bridging::Interface& i = material.interface;
    const bridging::FibreParams& f = material.fibre;
    const nlohmann::json summary = {{"status", "ok"},
                                    {"peak_stress_Pa", curve.peak_stress},
                                    {"delta_at_peak_m", curve.opening_at_peak},
                                    {"inputs",
                                     {{"vf", opts.vf},
                                      {"theta_min_deg", opts.theta_min_deg},
                                      {"theta_max_deg", opts.theta_max_deg},
                                      {"dist", opts.dist},
                                      {"tau0_Pa", i.frictional_bond},
                                      {"G_d_J_per_m2", i.chemical_bond},
                                      {"snubbing", i.snubbing},
                                      {"slip_hardening", i.slip_hardening},
                                      {"fibre_length_m", f.length},
                                      {"fibre_diameter_m", f.diameter},
                                      {"fibre_modulus_Pa", f.modulus},
                                      {"fibre_strength_Pa", f.strength},
                                      {"strength_reduction", f.strength_reduction},
                                      {"matrix_modulus_Pa", material.matrix_modulus},
                                      {"delta0_form", "source_study"},
                                      {"angle_cells", quadrature.angle_cells},
                                      {"embedment_cells", quadrature.embedment_cells},
                                      {"delta_max_m", openings.back()},
                                      {"delta_points", openings.size()}}}};

    create_output_directory(opts.out_dir);
    write_file_atomically(opts.out_dir / "bridging_curve.csv", csv);
    write_file_atomically(opts.out_dir / "summary.json", summary.dump(2) + "\n");
    draw_plots("plot_bridging.py", opts.out_dir); // bridging_curve.png
    return 0;
}

} // namespace ecc
