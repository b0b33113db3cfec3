// Validation of the random-population material law (bridging.md section 3) against the
// source study and Yang et al. (2008). Writes perf/validation/bridging_material_law.json;
// asserts only robust facts, the comparison itself is reported, not enforced.
#include <filesystem>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bridging/material.hpp"
#include "bridging/population.hpp"
#include "io/atomic_file.hpp"

namespace {

using namespace ecc::bridging;
constexpr double deg = std::numbers::pi / 180.0;

nlohmann::json law(double vf, AngleDensity density, double lo_deg, double hi_deg) {
    const BridgingCurve c =
        random_population_law(yang2008_material(vf), density, {lo_deg * deg, hi_deg * deg},
                              Quadrature{}, default_openings());
    return {{"vf", vf},
            {"dist", density == AngleDensity::uniform ? "uniform" : "sin"},
            {"theta_min_deg", lo_deg},
            {"theta_max_deg", hi_deg},
            {"peak_stress_Pa", c.peak_stress},
            {"delta_at_peak_m", c.opening_at_peak}};
}

TEST(BridgingValidation, MaterialLawByVolumeFractionDensityAndOrientation) {
    nlohmann::json groups = nlohmann::json::array();
    for (const double vf : {0.001, 0.005, 0.02}) {
        for (const AngleDensity d : {AngleDensity::uniform, AngleDensity::sine}) {
            groups.push_back(law(vf, d, 0, 90));
        }
    }
    const nlohmann::json low = law(0.02, AngleDensity::uniform, 0, 30);
    const nlohmann::json high = law(0.02, AngleDensity::uniform, 30, 90);
    groups.push_back(low);
    groups.push_back(high);
    const nlohmann::json report = {
        {"law", "bridging.md sections 2-3, default switches (source-study delta_0)"},
        {"references",
         {{"source_study_2pct_0_90", {{"peak_stress_Pa", 5.3e6}, {"delta_at_peak_m", 0.15e-3}}},
          {"yang2008_model_2pct",
           {{"peak_stress_Pa", "6.2e6-6.7e6"}, {"delta_at_peak_m", "93e-6-133e-6"}}}}},
        {"groups", groups}};
    const std::filesystem::path dir =
        std::filesystem::path(ECC_TESTS_DIR).parent_path() / "perf" / "validation";
    ecc::create_output_directory(dir);
    ecc::write_file_atomically(dir / "bridging_material_law.json", report.dump(2) + "\n");
    for (const nlohmann::json& g : groups) {
        fmt::print("V_f {:5.3f} {:7} {:2}-{:2} deg: peak {:6.3f} MPa at {:6.1f} um\n",
                   g["vf"].get<double>(), g["dist"].get<std::string>(),
                   g["theta_min_deg"].get<double>(), g["theta_max_deg"].get<double>(),
                   g["peak_stress_Pa"].get<double>() / 1e6,
                   g["delta_at_peak_m"].get<double>() * 1e6);
    }

    // Robust facts: steeply inclined fibres bridge less (0-30 deg beats 30-90 deg)...
    EXPECT_GT(low["peak_stress_Pa"].get<double>(), high["peak_stress_Pa"].get<double>());
    // ...so the sine density, which weights high angles, peaks below the uniform one;
    // and more fibres bridge more, at every density.
    for (std::size_t k = 0; k + 1 < 6; k += 2) {
        EXPECT_GT(groups[k]["peak_stress_Pa"].get<double>(),
                  groups[k + 1]["peak_stress_Pa"].get<double>());
    }
    for (std::size_t k = 0; k + 2 < 6; ++k) {
        EXPECT_GT(groups[k + 2]["peak_stress_Pa"].get<double>(),
                  groups[k]["peak_stress_Pa"].get<double>());
    }
    // 2 %, 0-90 deg: the same order of magnitude as both references (MPa at ~0.1 mm).
    EXPECT_GT(groups[4]["peak_stress_Pa"].get<double>(), 2e6);
    EXPECT_LT(groups[4]["peak_stress_Pa"].get<double>(), 15e6);
}

} // namespace
