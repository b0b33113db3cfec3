// RunSummary: the JSON keys are a public interface.
#include <array>

#include <gtest/gtest.h>

#include "io/run_summary.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

RunSummary example_summary() {
    RunSummary s;
    s.case_name = "slump_flow";
    s.dimension = 2;
    s.particles = {1000, 40, 200, 4};
    s.dx = 0.002;
    s.h = 0.0026;
    s.steps = 12345;
    s.simulated_time_s = 1.5;
    s.wall_time_s = 12.25;
    s.threads = 2;
    s.particle_steps_per_s = 1.2e6;
    s.status = "stopped: flow stopped";
    s.indices = {{"spread_m", 0.61}, {"final_height_m", 0.012}};
    return s;
}

TEST(RunSummary, JsonHasEveryRequiredKeyWithTheRightType) {
    const test::TempDir dir;
    example_summary().write(dir / "summary.json");
    const auto j = nlohmann::json::parse(test::read_text(dir / "summary.json"));

    ASSERT_TRUE(j.at("case").is_string());
    EXPECT_EQ(j.at("case"), "slump_flow");
    ASSERT_TRUE(j.at("dimension").is_number_integer());
    EXPECT_EQ(j.at("dimension"), 2);
    const auto& particles = j.at("particles");
    for (const char* key : {"mortar", "fibre", "boundary", "fibres"}) {
        EXPECT_TRUE(particles.at(key).is_number_unsigned()) << key;
    }
    EXPECT_EQ(particles.at("mortar"), 1000);
    EXPECT_EQ(particles.at("fibre"), 40);
    EXPECT_EQ(particles.at("boundary"), 200);
    EXPECT_EQ(particles.at("fibres"), 4);
    for (const char* key : {"dx", "h", "simulated_time_s", "wall_time_s", "particle_steps_per_s"}) {
        EXPECT_TRUE(j.at(key).is_number_float()) << key;
    }
    EXPECT_EQ(j.at("dx").get<double>(), 0.002);
    EXPECT_EQ(j.at("h").get<double>(), 0.0026);
    EXPECT_EQ(j.at("simulated_time_s").get<double>(), 1.5);
    EXPECT_EQ(j.at("wall_time_s").get<double>(), 12.25);
    EXPECT_EQ(j.at("particle_steps_per_s").get<double>(), 1.2e6);
    ASSERT_TRUE(j.at("steps").is_number_unsigned());
    EXPECT_EQ(j.at("steps"), 12345);
    ASSERT_TRUE(j.at("threads").is_number_integer());
    EXPECT_EQ(j.at("threads"), 2);
    ASSERT_TRUE(j.at("status").is_string());
    EXPECT_EQ(j.at("status"), "stopped: flow stopped");
    ASSERT_TRUE(j.at("indices").is_object());
    EXPECT_EQ(j.at("indices").size(), 2u);
    EXPECT_EQ(j.at("indices").at("spread_m").get<double>(), 0.61);
    EXPECT_EQ(j.at("indices").at("final_height_m").get<double>(), 0.012);
    EXPECT_TRUE(j.at("engine_version").is_string());
}

TEST(RunSummary, IsPrettyPrintedWithTwoSpacesInTheDocumentedOrder) {
    const std::string text = example_summary().to_json().dump(2);
    EXPECT_EQ(text.rfind("{\n  \"case\": \"slump_flow\",\n", 0), 0u) << text;
    EXPECT_NE(text.find("\n  \"particles\": {\n    \"mortar\": 1000,"), std::string::npos);
    EXPECT_LT(text.find("\"steps\""), text.find("\"status\""));
}

TEST(RunSummary, EmptyIndicesAreAnEmptyObject) {
    RunSummary s;
    const auto j = s.to_json();
    EXPECT_TRUE(j.at("indices").is_object());
    EXPECT_EQ(j.at("status"), "ok");
}

TEST(RunSummary, CountsParticlesByKindAndFibres) {
    Particles particles(2);
    const std::array<Real, 2> at{0.0, 0.0};
    particles.add(Kind::mortar, at, 2100.0, 1e-6);
    particles.add(Kind::mortar, at, 2100.0, 1e-6);
    particles.add(Kind::fibre, at, 1500.0, 1e-6, 0);
    particles.add(Kind::fibre, at, 1500.0, 1e-6, 0);
    particles.add(Kind::fibre, at, 1500.0, 1e-6, 5);
    particles.add(Kind::boundary, at, 2000.0, 1e-6);
    const ParticleCounts counts = count_particles(particles);
    EXPECT_EQ(counts.mortar, 2u);
    EXPECT_EQ(counts.fibre, 3u);
    EXPECT_EQ(counts.boundary, 1u);
    EXPECT_EQ(counts.fibres, 2u);
}

} // namespace
} // namespace ecc
