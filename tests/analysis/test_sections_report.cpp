// write_sections_report: every file is there with its columns, and its values are those of
// the analysis structs (CsvTable and nlohmann::json print doubles that read back exactly).
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/sections.hpp"
#include "analysis/sections_report.hpp"
#include "bridging/population.hpp"
#include "io/io_test_support.hpp"

namespace ecc::analysis {
namespace {

constexpr double mm = 1e-3;
constexpr double deg = std::numbers::pi / 180.0;

struct Csv {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

Csv read_csv(const std::filesystem::path& path) {
    std::istringstream text(test::read_text(path));
    Csv csv;
    std::string line;
    std::getline(text, line);
    for (std::istringstream header(line); std::getline(header, line, ',');) {
        csv.columns.push_back(line);
    }
    while (std::getline(text, line)) {
        std::vector<double> row;
        std::string cell;
        for (std::istringstream cells(line); std::getline(cells, cell, ',');) {
            row.push_back(std::stod(cell));
        }
        csv.rows.push_back(row);
    }
    return csv;
}

// A straight fibre from (x0, y0, z0) along angle alpha to x in the x-z plane.
FibreChain straight(double x0, double z0, double length, double alpha, int points) {
    FibreChain f;
    const Eigen::Vector3d start(x0, 3 * mm, z0);
    const Eigen::Vector3d step =
        length / (points - 1) * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
    for (int k = 0; k < points; ++k) {
        f.points.push_back(start + k * step);
    }
    f.initial_length = length;
    return f;
}

struct Fixture {
    std::vector<FibreChain> fibres{straight(0.5 * mm, 1 * mm, 12 * mm, 20 * deg, 13),
                                   straight(3.1 * mm, 6 * mm, 12.5 * mm, 0.0, 14),
                                   straight(1.3 * mm, 2 * mm, 6 * mm, 55 * deg, 7)};
    SectionsReportInputs inputs;
    SpecimenSections result;

    Fixture() {
        inputs.box.hi = Eigen::Vector3d(16 * mm, 10 * mm, 10 * mm);
        inputs.options.openings = bridging::uniform_openings(2.5e-3, 101);
        inputs.source = {{"test", "fixture"}};
        result = analyse_sections(fibres, inputs.box, inputs.options);
    }
};

TEST(SectionsReport, EveryFileHasItsColumnsAndTheStructsValues) {
    const Fixture f;
    const test::TempDir dir;
    write_sections_report(dir / "analysis", f.result, f.inputs);
    const std::vector<SectionResult>& sections = f.result.sections;
    ASSERT_EQ(sections.size(), 8u);

    const Csv table = read_csv(dir / "analysis" / std::string(sections_csv));
    EXPECT_EQ(table.columns, (std::vector<std::string>{
                                 "section", "x_m", "crossings", "theoretical_crossings",
                                 "orientation_factor", "peak_stress_Pa", "delta_at_peak_m"}));
    ASSERT_EQ(table.rows.size(), sections.size());
    for (std::size_t i = 0; i < sections.size(); ++i) {
        const SectionResult& s = sections[i];
        EXPECT_EQ(table.rows[i],
                  (std::vector<double>{static_cast<double>(i), s.x, static_cast<double>(s.count()),
                                       s.theoretical_count, s.orientation_factor, s.peak.stress,
                                       s.peak.opening}));
    }

    const Csv curves = read_csv(dir / "analysis" / std::string(section_curves_csv));
    ASSERT_EQ(curves.columns.size(), sections.size() + 1);
    EXPECT_EQ(curves.columns[0], "delta_m");
    EXPECT_EQ(curves.columns[3], "section_2_sigma_Pa");
    ASSERT_EQ(curves.rows.size(), f.result.openings.size());
    for (std::size_t k = 0; k < curves.rows.size(); ++k) {
        EXPECT_EQ(curves.rows[k][0], f.result.openings[k]);
        for (std::size_t i = 0; i < sections.size(); ++i) {
            EXPECT_EQ(curves.rows[k][i + 1], sections[i].stress[k]);
        }
    }

    const Csv histograms = read_csv(dir / "analysis" / std::string(angle_histograms_csv));
    EXPECT_EQ(histograms.columns[0], "bin_lo_deg");
    EXPECT_EQ(histograms.columns[1], "bin_hi_deg");
    EXPECT_EQ(histograms.columns.back(), "section_7_count");
    ASSERT_EQ(histograms.rows.size(), 18u);
    EXPECT_EQ(histograms.rows[4][0], 20.0);
    EXPECT_EQ(histograms.rows[4][1], 25.0);
    for (std::size_t b = 0; b < 18; ++b) {
        for (std::size_t i = 0; i < sections.size(); ++i) {
            EXPECT_EQ(histograms.rows[b][i + 2], static_cast<double>(sections[i].histogram[b]));
        }
    }

    const Csv layers = read_csv(dir / "analysis" / std::string(layers_csv));
    EXPECT_EQ(layers.columns, (std::vector<std::string>{"z_lo_m", "z_hi_m", "fibre_ratio"}));
    ASSERT_EQ(layers.rows.size(), f.result.layers.size());
    for (std::size_t l = 0; l < layers.rows.size(); ++l) {
        const FibreLayer& layer = f.result.layers[l];
        EXPECT_EQ(layers.rows[l], (std::vector<double>{layer.z_lo, layer.z_hi, layer.fibre_ratio}));
    }

    const Csv fibres = read_csv(dir / "analysis" / std::string(fibres_csv));
    EXPECT_EQ(fibres.columns,
              (std::vector<std::string>{"fibre", "bending_ratio", "end_to_end_ratio"}));
    ASSERT_EQ(fibres.rows.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const FibreShape& shape = f.result.shapes.per_fibre[k];
        EXPECT_EQ(fibres.rows[k], (std::vector<double>{static_cast<double>(k), shape.bending_ratio,
                                                       shape.end_to_end_ratio}));
    }
}

TEST(SectionsReport, SummaryHoldsThePeaksMeansAndInputs) {
    const Fixture f;
    const test::TempDir dir;
    write_sections_report(dir.path(), f.result, f.inputs);
    const nlohmann::json summary =
        nlohmann::json::parse(test::read_text(dir / std::string(sections_summary_json)));
    const std::vector<SectionResult>& sections = f.result.sections;

    EXPECT_EQ(summary.at("status"), "ok");
    EXPECT_EQ(summary.at("section_count"), sections.size());
    EXPECT_EQ(summary.at("fibre_count"), 3);
    EXPECT_EQ(summary.at("fibres_per_crossing").get<double>(), f.result.fibres_per_crossing);
    double sum = 0.0, lo = INFINITY, hi = 0.0, theta = 0.0;
    int crossed = 0;
    for (std::size_t i = 0; i < sections.size(); ++i) {
        const nlohmann::json& s = summary.at("sections").at(i);
        EXPECT_EQ(s.at("x_m").get<double>(), sections[i].x);
        EXPECT_EQ(s.at("crossings"), sections[i].count());
        EXPECT_EQ(s.at("theoretical_crossings").get<double>(), sections[i].theoretical_count);
        EXPECT_EQ(s.at("orientation_factor").get<double>(), sections[i].orientation_factor);
        EXPECT_EQ(s.at("peak_stress_Pa").get<double>(), sections[i].peak.stress);
        EXPECT_EQ(s.at("delta_at_peak_m").get<double>(), sections[i].peak.opening);
        sum += sections[i].peak.stress;
        lo = std::min(lo, sections[i].peak.stress);
        hi = std::max(hi, sections[i].peak.stress);
        if (sections[i].count() > 0) {
            theta += sections[i].orientation_factor;
            ++crossed;
        }
    }
    EXPECT_EQ(summary.at("mean_peak_stress_Pa").get<double>(), sum / sections.size());
    EXPECT_EQ(summary.at("min_peak_stress_Pa").get<double>(), lo);
    EXPECT_EQ(summary.at("max_peak_stress_Pa").get<double>(), hi);
    EXPECT_GT(lo, 0.0);
    EXPECT_EQ(summary.at("mean_orientation_factor").get<double>(), theta / crossed);
    EXPECT_EQ(summary.at("mean_bending_ratio").get<double>(), f.result.shapes.mean_bending_ratio);
    EXPECT_EQ(summary.at("mean_end_to_end_ratio").get<double>(),
              f.result.shapes.mean_end_to_end_ratio);
    const nlohmann::json& inputs = summary.at("inputs");
    EXPECT_EQ(inputs.at("box").at("x_max_m").get<double>(), 16 * mm);
    EXPECT_EQ(inputs.at("section_spacing_m").get<double>(), 2 * mm);
    EXPECT_EQ(inputs.at("layer_spacing_m").get<double>(), 4 * mm);
    EXPECT_EQ(inputs.at("vf").get<double>(), 0.02);
    EXPECT_EQ(inputs.at("delta_points"), 101);
    EXPECT_EQ(inputs.at("source").at("test"), "fixture");
}

TEST(SectionsReport, AResultWithoutCurvesWritesNothing) {
    const Fixture f;
    const SpecimenSections geometry = analyse_geometry(f.fibres, f.inputs.box, f.inputs.options);
    const test::TempDir dir;
    EXPECT_THROW(write_sections_report(dir / "analysis", geometry, f.inputs),
                 std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir / "analysis"));
}

} // namespace
} // namespace ecc::analysis
