// The run loop's outputs: snapshots and their index, the monitors (with the fibres' shape
// when the fluid carries fibres), fibres.csv, and the summary's counts.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "run/flow_run.hpp"
#include "scene/lattice_fill.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FlowRun, WritesSnapshotsMonitorsAndTheFibresShape) {
    ParameterSchema schema;
    SolverDefaults defaults = default_solver_settings(2);
    defaults.rheology = "newtonian";
    defaults.rho0 = 1000;
    defaults.mu_b = 1.0;
    defaults.t_end = 0.002;
    defaults.output_interval = 0.001;
    add_solver_parameters(schema, defaults);
    const Config config("test", schema);
    const SolverSettings s = read_solver_settings(config, 2);

    FlowScene<2> scene;
    scene.fill_height = 0.02;
    scene.lower = {-0.02, -0.02};
    scene.upper = {0.04, 0.04};
    const auto eos = TaitEquationOfState::from_fill_height(1000, s.coef_c, 9.81, 0.02);
    add_lattice_fill<2>(scene.fluid, {0, 0}, {0.02, 0.02}, s.dx, 0.02, eos, 0.0);
    FibreParameters fibre;
    fibre.particles_per_fibre = 3;
    fibre.length = 0.004;
    ParticleIndex previous = 0;
    for (int k = 0; k < 3; ++k) { // straight, at rest length, along x
        const Real x[2] = {0.006 + k * fibre.rest_length(), 0.0101};
        const ParticleIndex i = scene.fluid.add(Kind::fibre, x, 1000, 4e-3, 0);
        if (k > 0) {
            scene.fluid.links.add(previous, i, fibre.rest_length());
        }
        previous = i;
    }
    scene.fibres = fibre;

    const fs::path out = fs::temp_directory_path() / ("ecc_flow_run_" + std::to_string(::getpid()));
    fs::remove_all(out);
    fs::create_directories(out);
    RunSummary summary;
    RunContext context{config, out, 1, summary};
    context.open_output = [] {}; // the directory is made above (the run driver's job)
    run_flow<2>(context, std::move(scene), s, FlowMeasurements<2>{});

    EXPECT_EQ(summary.status, "ok");
    EXPECT_EQ(summary.particles.mortar, 100u);
    EXPECT_EQ(summary.particles.fibre, 3u);
    EXPECT_EQ(summary.particles.fibres, 1u);
    EXPECT_GE(summary.simulated_time_s, 0.002);
    EXPECT_GT(summary.steps, 0u);
    // A straight fibre at rest length in fluid at rest: its shape ratios stay 1 to well
    // within 1 % over 2 ms (the links only pull, and nothing bends it).
    EXPECT_NEAR(summary.indices.at("fibre_bending_ratio_mean"), 1.0, 1e-2);
    EXPECT_NEAR(summary.indices.at("fibre_end_to_end_ratio_mean"), 1.0, 1e-2);

    // Every phase that ran was timed (link forces too: the fibre is in the fluid), and the
    // summary's shares add up to 1.
    for (const Phase phase : {Phase::neighbours, Phase::gradient_pass, Phase::force_pass,
                              Phase::link_forces, Phase::integration, Phase::output}) {
        EXPECT_GT(summary.phases.seconds(phase), 0.0) << to_string(phase);
    }
    const auto json = summary.to_json();
    double shares = 0;
    for (const auto& phase : json["phases"]) {
        shares += phase["share"].get<double>();
    }
    EXPECT_NEAR(shares, 1.0, 1e-12);

    const std::string monitors = slurp(out / "monitors.csv");
    EXPECT_EQ(monitors.rfind("time_s,dt_s,step,kinetic_energy_J,max_speed_m_s,dt_limit,"
                             "fibre_bending_ratio_mean",
                             0),
              0u)
        << monitors.substr(0, 200);
    EXPECT_GE(std::count(monitors.begin(), monitors.end(), '\n'), 3); // header + t = 0, 1, 2 ms
    EXPECT_NE(slurp(out / "fibres.csv").find("fibre,particles,bending_ratio,end_to_end_ratio"),
              std::string::npos);
    const std::string index = slurp(out / "snapshots.pvd");
    EXPECT_NE(index.find("snapshots/step_000000.vtu"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "snapshots" / "step_000000.vtu"));
    fs::remove_all(out);
}

} // namespace
} // namespace ecc
