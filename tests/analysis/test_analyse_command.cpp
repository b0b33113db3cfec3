// `ecc_engine analyse` end to end on synthetic run directories (a particle snapshot and its
// snapshots.pvd written here): exact orientation factors of known straight fibres, bad input
// refused with exit 2 and one line naming the option or path, and the PNG plots (also the
// monitors' of a flow run).
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/sections.hpp"
#include "engine_run_support.hpp"
#include "io/io_test_support.hpp"
#include "io/particle_snapshot.hpp"
#include "io/plots.hpp"
#include "io/pvd_index.hpp"

namespace ecc {
namespace {

constexpr double mm = 1e-3;
constexpr double deg = std::numbers::pi / 180.0;
constexpr const char* box_arg = "--box=0:0.02,0:0.01,0:0.01";

using test::Command;
using test::run_engine;

struct Fibre {
    double x0, z0, length, alpha; // start, length and angle to x in the x-z plane
    int points;
};

// Mortar particles around, and each fibre a chain of fibre particles with its links.
Particles specimen(const std::vector<Fibre>& fibres) {
    Particles particles(3);
    for (int k = 0; k < 4; ++k) {
        const std::array<Real, 3> at{(2.5 + 5 * k) * mm, 5 * mm, 5 * mm};
        particles.add(Kind::mortar, at, 2100.0, 1e-6);
    }
    for (std::size_t f = 0; f < fibres.size(); ++f) {
        const Fibre& fibre = fibres[f];
        const double step = fibre.length / (fibre.points - 1);
        for (int k = 0; k < fibre.points; ++k) {
            const std::array<Real, 3> at{fibre.x0 + k * step * std::cos(fibre.alpha), 4 * mm,
                                         fibre.z0 + k * step * std::sin(fibre.alpha)};
            const ParticleIndex i =
                particles.add(Kind::fibre, at, 1300.0, 1e-7, static_cast<std::int32_t>(f));
            if (k > 0) {
                particles.links.add(i - 1, i, step);
            }
        }
    }
    return particles;
}

// The fibres as the analysis sees them, from the same particle positions.
std::vector<analysis::FibreChain> chains_of(const Particles& particles) {
    std::vector<analysis::FibreChain> chains;
    for (const auto& polyline : fibre_polylines(particles)) {
        analysis::FibreChain chain;
        chain.initial_length = 0.012;
        for (const ParticleIndex i : polyline) {
            chain.points.emplace_back(particles.x[0][i], particles.x[1][i], particles.x[2][i]);
        }
        chains.push_back(chain);
    }
    return chains;
}

// A run directory: an early snapshot (every fibre along x) and the final one, indexed.
void write_run(const std::filesystem::path& run, const Particles& final_state) {
    std::filesystem::create_directories(run / "snapshots");
    write_particle_snapshot(run / "snapshots/step_000000.vtu",
                            specimen({{1 * mm, 5 * mm, 12 * mm, 0.0, 13}}));
    write_particle_snapshot(run / "snapshots/step_000100.vtu", final_state);
    PvdIndex index;
    index.add(0.0, "snapshots/step_000000.vtu");
    index.add(1.0, "snapshots/step_000100.vtu");
    index.write(run / "snapshots.pvd");
}

// 0 deg over x 0.5-12.5 mm, 30 deg over 4.2-14.59 mm, 60 deg over 9.7-14.2 mm: the sections
// at x = 1, 3, ..., 19 mm see known sets of them (none from x = 15 mm on).
const std::vector<Fibre> known_fibres{{0.5 * mm, 5 * mm, 12 * mm, 0.0, 13},
                                      {4.2 * mm, 1 * mm, 12 * mm, 30 * deg, 13},
                                      {9.7 * mm, 1 * mm, 9 * mm, 60 * deg, 10}};

TEST(AnalyseCommand, GivesTheExactOrientationFactorsOfStraightFibres) {
    const test::TempDir dir;
    const Particles particles = specimen(known_fibres);
    write_run(dir / "run", particles);
    const Command c =
        run_engine(dir, fmt::format("analyse '{}' {} --out '{}'", (dir / "run").string(), box_arg,
                                    (dir / "report").string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    const nlohmann::json summary =
        nlohmann::json::parse(test::read_text(dir / "report/summary.json"));
    ASSERT_EQ(summary.at("section_count"), 10);
    EXPECT_EQ(summary.at("fibre_count"), 3);
    EXPECT_EQ(summary.at("inputs").at("source").at("snapshot"), "snapshots/step_000100.vtu");

    const double c30 = std::cos(30 * deg), c60 = std::cos(60 * deg);
    const std::vector<double> expected{1.0,
                                       1.0,
                                       (1 + c30) / 2,
                                       (1 + c30) / 2,
                                       (1 + c30) / 2,
                                       (1 + c30 + c60) / 3,
                                       (c30 + c60) / 2,
                                       0.0,
                                       0.0,
                                       0.0};
    const analysis::SpecimenSections in_process = analysis::analyse_geometry(
        chains_of(particles), analysis::SpecimenBox{{0, 0, 0}, {0.02, 0.01, 0.01}}, {});
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const double theta = summary.at("sections").at(i).at("orientation_factor");
        EXPECT_NEAR(theta, expected[i], 1e-12) << "section " << i;
        EXPECT_EQ(test::bits(theta), test::bits(in_process.sections[i].orientation_factor));
    }
    EXPECT_GT(summary.at("max_peak_stress_Pa").get<double>(), 0.0);
    EXPECT_EQ(summary.at("min_peak_stress_Pa").get<double>(), 0.0); // sections 7-9: no fibre
    for (const char* file : {"sections.csv", "section_curves.csv", "angle_histograms.csv",
                             "layers.csv", "fibres.csv"}) {
        EXPECT_TRUE(std::filesystem::exists(dir / "report" / file)) << file;
    }
}

TEST(AnalyseCommand, WritesIntoRunDirAnalysisByDefault) {
    const test::TempDir dir;
    write_run(dir / "run", specimen(known_fibres));
    const Command c =
        run_engine(dir, fmt::format("analyse '{}' {}", (dir / "run").string(), box_arg));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "run/analysis/summary.json"));
}

void write_config(const std::filesystem::path& run, const std::string& text) {
    std::ofstream(run / "config.toml") << text;
}

// A `beam` run's directory (its config.toml, as the run writes it, with a coarser section
// spacing): without --box the analysis takes the case's specimen, the mould's inside up to
// its depth T = 0.05 m, so a fibre above it (in the funnel box) is left out, and its keys;
// an option given (the box too) wins over the run's.
TEST(AnalyseCommand, TakesACastingRunsSpecimenAndKeysFromItsConfig) {
    const test::TempDir dir;
    const std::filesystem::path run = dir / "run";
    std::vector<Fibre> fibres = known_fibres;
    fibres.push_back({0.1, 0.08, 12 * mm, 0.0, 13}); // 80 mm up: above the specimen
    const Particles particles = specimen(fibres);
    write_run(run, particles);
    write_config(run, "case = 'beam'\nsection_spacing = 0.01\n");

    Command c = run_engine(dir, fmt::format("analyse '{}'", run.string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "analysis/summary.json"));
    EXPECT_EQ(summary.at("fibre_count"), 3);
    EXPECT_EQ(summary.at("section_count"), 34); // 0.34 m at 0.01 m
    EXPECT_EQ(summary.at("inputs").at("source").at("case"), "beam");
    const nlohmann::json& box = summary.at("inputs").at("box");
    EXPECT_EQ(box.at("x_max_m"), 0.34);
    EXPECT_EQ(box.at("y_max_m"), 0.12);
    EXPECT_EQ(box.at("z_max_m"), 0.05);
    std::vector<analysis::FibreChain> inside = chains_of(particles);
    inside.pop_back();
    analysis::SectionsOptions options;
    options.section_spacing = 0.01;
    const analysis::SpecimenSections expected = analysis::analyse_geometry(
        inside, analysis::SpecimenBox{{0, 0, 0}, {0.34, 0.12, 0.05}}, options);
    for (std::size_t i = 0; i < expected.sections.size(); ++i) {
        EXPECT_EQ(test::bits(summary.at("sections").at(i).at("orientation_factor")),
                  test::bits(expected.sections[i].orientation_factor))
            << "section " << i;
    }

    c = run_engine(dir, fmt::format("analyse '{}' --section-spacing 0.02", run.string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    summary = nlohmann::json::parse(test::read_text(run / "analysis/summary.json"));
    EXPECT_EQ(summary.at("section_count"), 17);

    c = run_engine(dir, fmt::format("analyse '{}' {}", run.string(), box_arg)); // 0.02 m long
    ASSERT_EQ(c.exit_status, 0) << c.err;
    summary = nlohmann::json::parse(test::read_text(run / "analysis/summary.json"));
    EXPECT_EQ(summary.at("section_count"), 2); // the run's 0.01 m spacing
    EXPECT_EQ(summary.at("inputs").at("box").at("x_max_m"), 0.02);
}

// `slab-2d`: a 2D run's fibres, (x, z) in its plane, go into the specimen's middle plane,
// so a fibre at 30 deg to x crosses its sections at exactly that angle.
TEST(AnalyseCommand, PlacesA2DCastingRunsFibresInTheSpecimensPlane) {
    const test::TempDir dir;
    const std::filesystem::path run = dir / "run";
    Particles plane(2);
    const double step = 12 * mm / 12, alpha = 30 * deg;
    for (int k = 0; k < 13; ++k) {
        const std::array<Real, 2> at{0.1 + k * step * std::cos(alpha),
                                     0.01 + k * step * std::sin(alpha)};
        const ParticleIndex i = plane.add(Kind::fibre, at, 1300.0, 1e-7, 0);
        if (k > 0) {
            plane.links.add(i - 1, i, step);
        }
    }
    write_run(run, plane);
    write_config(run, "case = 'slab-2d'\n");
    const Command c = run_engine(dir, fmt::format("analyse '{}'", run.string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    const nlohmann::json summary =
        nlohmann::json::parse(test::read_text(run / "analysis/summary.json"));
    EXPECT_EQ(summary.at("fibre_count"), 1);
    int crossed = 0;
    for (const nlohmann::json& section : summary.at("sections")) {
        if (section.at("crossings").get<int>() > 0) {
            EXPECT_NEAR(section.at("orientation_factor").get<double>(), std::cos(alpha), 1e-12);
            ++crossed;
        }
    }
    EXPECT_EQ(crossed, 5); // x = 0.101 ... 0.109 m: the fibre spans 0.1 to 0.1104 m
}

// Exit 2, one stderr line naming `names`, nothing written into the run or the out dir.
void expect_refused(const test::TempDir& dir, const std::filesystem::path& run,
                    const std::string& options, const std::string& names) {
    const Command c = run_engine(dir, fmt::format("analyse '{}' {} --out '{}'", run.string(),
                                                  options, (dir / "report").string()));
    EXPECT_EQ(c.exit_status, 2) << options << ": " << c.err;
    EXPECT_NE(c.err.find(names), std::string::npos) << c.err;
    EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "report")) << options;
    EXPECT_FALSE(std::filesystem::exists(run / "analysis")) << options;
}

TEST(AnalyseCommand, RefusesBadOptionsNamingThem) {
    const test::TempDir dir;
    const std::filesystem::path run = dir / "run";
    write_run(run, specimen(known_fibres));
    expect_refused(dir, run, "", "--box"); // no config.toml
    write_config(run, "case = 'vfunnel'\n");
    expect_refused(dir, run, "", "--box"); // not a casting case
    write_config(run, "case = 'beam'\nsection_spacing = 0.5\n");
    expect_refused(dir, run, "", "section_spacing (config.toml)"); // longer than the mould's 0.34 m
    std::filesystem::remove(run / "config.toml");
    expect_refused(dir, run, "--box 0:0.02,0:0.01", "--box");
    expect_refused(dir, run, "--box 0:0.02,0:0.01,0:zero", "--box");
    expect_refused(dir, run, "--box 0:0.02,0:0.01,0:0.01,0:1", "--box");
    expect_refused(dir, run, "--box 0.02:0,0:0.01,0:0.01", "--box");
    expect_refused(dir, run, "--box 0:0.02,0.01:0.01,0:0.01", "--box");
    expect_refused(dir, run, fmt::format("{} --vf 0.03", box_arg), "--vf");
    expect_refused(dir, run, fmt::format("{} --fibre-length 0", box_arg), "--fibre-length");
    expect_refused(dir, run, fmt::format("{} --section-spacing 0.05", box_arg),
                   "--section-spacing");
    expect_refused(dir, run, fmt::format("{} --layer-spacing -1", box_arg), "--layer-spacing");
}

TEST(AnalyseCommand, RefusesRunsWithoutAUsableSnapshotNamingThePath) {
    const test::TempDir dir;
    expect_refused(dir, dir / "no_such_run", box_arg, "RUN_DIR");

    std::filesystem::create_directories(dir / "empty_run");
    expect_refused(dir, dir / "empty_run", box_arg, "snapshots.pvd");

    std::filesystem::create_directories(dir / "unindexed_run");
    PvdIndex{}.write(dir / "unindexed_run/snapshots.pvd");
    expect_refused(dir, dir / "unindexed_run", box_arg, "snapshots.pvd");

    write_run(dir / "mortar_only", specimen({}));
    expect_refused(dir, dir / "mortar_only", box_arg, "step_000100.vtu");

    write_run(dir / "truncated", specimen(known_fibres));
    const std::filesystem::path last = dir / "truncated/snapshots/step_000100.vtu";
    std::filesystem::resize_file(last, std::filesystem::file_size(last) / 2);
    expect_refused(dir, dir / "truncated", box_arg, "step_000100.vtu");
}

bool matplotlib_available() {
    return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

void expect_non_empty_png(const std::filesystem::path& file) {
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    EXPECT_GT(std::filesystem::file_size(file), 1000u) << file;
    EXPECT_EQ(test::read_text(file).substr(1, 3), "PNG") << file;
}

TEST(Plots, AnalyseDrawsItsPngs) {
    if (!matplotlib_available()) {
        GTEST_SKIP() << "matplotlib is not importable by /usr/bin/python3";
    }
    const test::TempDir dir;
    write_run(dir / "run", specimen(known_fibres));
    const Command c =
        run_engine(dir, fmt::format("analyse '{}' {}", (dir / "run").string(), box_arg));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    EXPECT_EQ(c.out.find("warning"), std::string::npos) << c.out;
    for (const char* png : {"section_curves.png", "sections_along_x.png", "section_counts.png",
                            "layers.png", "angle_histograms.png"}) {
        expect_non_empty_png(dir / "run/analysis" / png);
    }
}

TEST(Plots, BridgingDrawsItsCurve) {
    if (!matplotlib_available()) {
        GTEST_SKIP() << "matplotlib is not importable by /usr/bin/python3";
    }
    const test::TempDir dir;
    const Command c =
        run_engine(dir, fmt::format("bridging --out '{}'", (dir / "bridging").string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    expect_non_empty_png(dir / "bridging/bridging_curve.png");
}

TEST(Plots, AFlowRunDrawsItsMonitors) {
    if (!matplotlib_available()) {
        GTEST_SKIP() << "matplotlib is not importable by /usr/bin/python3";
    }
    const test::TempDir dir;
    const Command c = run_engine(dir, fmt::format("--case dambreak-2d --set t_end=0.01 "
                                                  "--set output_interval=0.005 --out '{}'",
                                                  (dir / "run").string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    EXPECT_EQ(c.err.find("plots:"), std::string::npos) << c.err;
    expect_non_empty_png(dir / "run/monitors.png");
    EXPECT_FALSE(std::filesystem::exists(dir / "run/monitors.png.partial"));
    expect_non_empty_png(dir / "run/final.png");
}

// The 3D rendering (side view and mid-section) of a run with fibres: the script reads
// every array of the snapshot and checks its point count, so a reader out of step with
// io/vtu_writer fails here as a "plots:" warning.
TEST(Plots, A3DRunWithFibresRendersItsLastSnapshot) {
    if (!matplotlib_available()) {
        GTEST_SKIP() << "matplotlib is not importable by /usr/bin/python3";
    }
    const test::TempDir dir;
    const Command c = run_engine(dir, fmt::format("--case slump-mini --set dx=0.008 "
                                                  "--set t_end=0.004 --set output_interval=0.002 "
                                                  "--threads 2 --out '{}'",
                                                  (dir / "run").string()));
    ASSERT_EQ(c.exit_status, 0) << c.err;
    EXPECT_EQ(c.err.find("plots:"), std::string::npos) << c.err;
    expect_non_empty_png(dir / "run/final.png");
}

TEST(Plots, AFailingScriptIsOneWarningAndTheRunGoesOn) {
    const test::TempDir dir;
    EXPECT_FALSE(draw_plots("no_such_script.py", dir.path()));
}

} // namespace
} // namespace ecc
