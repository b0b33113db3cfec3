// Config: schema defaults, TOML tables as dotted keys, typed --set parsing, and the
// resolved TOML reading back to the same values, bit for bit.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config/config.hpp"
#include "core/error.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

ParameterSchema schema() {
    ParameterSchema s;
    s.real("dx", 0.004, "m", "spacing", 1e-4, 0.1)
        .integer("steps", 10, "step count", 0, 1000)
        .boolean("xsph", true, "XSPH smoothing")
        .choice("kernel", "cubic_spline", {"cubic_spline", "wendland_c2"}, "kernel")
        .text("label", "plain", "free text")
        .real("material.rho0", 2065.0, "kg/m^3", "density", 1.0, 1e5)
        .real("material.mu_B", 17.0, "Pa s", "plastic viscosity", 0.0, 1e6);
    return s;
}

fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
    std::ofstream(p) << text;
    return p;
}

TEST(Config, DefaultsComeFromTheSchema) {
    const Config c("demo", schema());
    EXPECT_EQ(c.real("dx"), 0.004);
    EXPECT_EQ(c.integer("steps"), 10);
    EXPECT_TRUE(c.boolean("xsph"));
    EXPECT_EQ(c.text("kernel"), "cubic_spline");
    EXPECT_EQ(c.real("material.rho0"), 2065.0);
}

TEST(Config, FileTablesAreDottedKeysAndIntegersServeRealKeys) {
    Config c("demo", schema());
    const auto f = write("tables.toml", "dx = 0.002\n[material]\nrho0 = 2000\nmu_B = 20.5\n");
    c.apply_file(f);
    EXPECT_EQ(c.real("dx"), 0.002);
    EXPECT_EQ(c.real("material.rho0"), 2000.0);
    EXPECT_EQ(c.real("material.mu_B"), 20.5);
    // A dotted key on the command line reaches the same setting.
    c.apply_assignment("material.rho0=2100.5");
    EXPECT_EQ(c.real("material.rho0"), 2100.5);
    fs::remove(f);
}

TEST(Config, AssignmentsAreReadAsTheKeysType) {
    Config c("demo", schema());
    c.apply_assignment("steps=42");
    c.apply_assignment("xsph=false");
    c.apply_assignment("label=a b=c");
    EXPECT_EQ(c.integer("steps"), 42);
    EXPECT_FALSE(c.boolean("xsph"));
    EXPECT_EQ(c.text("label"), "a b=c");
    EXPECT_THROW(c.apply_assignment("steps=4.5"), InputError);
    EXPECT_THROW(c.apply_assignment("xsph=yes"), InputError);
    EXPECT_THROW(c.apply_assignment("steps=1001"), InputError);
    EXPECT_THROW(c.apply_assignment("=3"), InputError);
    EXPECT_THROW(c.apply_assignment("dx"), InputError);
    EXPECT_THROW(c.apply_assignment("dx=nan"), InputError);
}

TEST(Config, AFailedAssignmentLeavesTheValue) {
    Config c("demo", schema());
    EXPECT_THROW(c.apply_assignment("dx=1.0"), InputError);
    EXPECT_EQ(c.real("dx"), 0.004);
}

TEST(Config, ResolvedTomlReadsBackBitForBit) {
    Config c("demo", schema());
    c.apply_assignment("dx=0.0033333333333333335");
    c.apply_assignment("steps=7");
    c.apply_assignment("xsph=false");
    c.apply_assignment("kernel=wendland_c2");
    c.apply_assignment("label=quote \" and backslash \\ and 'single'");
    c.apply_assignment("material.mu_B=1e-300");
    const auto f = write("resolved.toml", c.to_toml());
    Config back("demo", schema());
    back.apply_file(f);
    EXPECT_EQ(back.real("dx"), c.real("dx"));
    EXPECT_EQ(back.integer("steps"), 7);
    EXPECT_FALSE(back.boolean("xsph"));
    EXPECT_EQ(back.text("kernel"), "wendland_c2");
    EXPECT_EQ(back.text("label"), c.text("label"));
    EXPECT_EQ(back.real("material.mu_B"), 1e-300);
    EXPECT_EQ(back.real("material.rho0"), 2065.0);
    EXPECT_EQ(Config::case_name_in_file(f), "demo");
    fs::remove(f);
}

TEST(Config, ReadingAnUndeclaredKeyIsAProgrammingError) {
    const Config c("demo", schema());
    EXPECT_THROW(static_cast<void>(c.real("nope")), std::logic_error);
    EXPECT_THROW(static_cast<void>(c.integer("dx")), std::logic_error);
}

} // namespace
} // namespace ecc
