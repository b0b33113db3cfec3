// Bad geometry keys of the workability tests and castings: exit status 2, one line on
// stderr naming the key, and nothing written (as every bad input: docs/user-guide.md, "Running").
#include <gtest/gtest.h>

#include "cases/case_run_support.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

class CaseKeysTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ecc_case_keys_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    void expect_bad_input(const std::string& arguments, const std::string& key) const {
        const fs::path out = dir_ / "run";
        const test::EngineResult r = test::run_engine(arguments + " --out " + out.string(), dir_);
        EXPECT_EQ(r.status, 2) << arguments << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(key), std::string::npos) << "'" << key << "' not in: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << arguments << ": bad input must write nothing";
    }

    fs::path dir_;
};

TEST_F(CaseKeysTest, OutOfRangeValues) {
    expect_bad_input("--case slump-mini-2d --set cone_height=0", "cone_height");
    expect_bad_input("--case ubox --set bar_count=-1", "bar_count");
    expect_bad_input("--case vfunnel --set lid_speed=-1", "lid_speed");
    expect_bad_input("--case beam --set casting=side", "casting");
}

TEST_F(CaseKeysTest, InconsistentGeometry) {
    expect_bad_input("--case slump --set plate_width=0.15", "plate_width");
    expect_bad_input("--case vfunnel --set funnel_outlet_width=0.3", "funnel_top_width");
    expect_bad_input("--case vfunnel --set container_length=0.2", "container_length");
    expect_bad_input("--case ubox --set bar_spacing=0.01", "bar_spacing");
    expect_bad_input("--case ubox --set bar_count=12", "bar_count");
    expect_bad_input("--case ubox --set fill_height=0.45", "fill_height");
    expect_bad_input("--case beam-t30 --set funnel_length=0.4", "funnel_length");
    expect_bad_input("--case beam --set lid_height=0.04", "lid_height");
    expect_bad_input("--case slab-2d --set mould_depth=0.3", "lid_height");
}

TEST_F(CaseKeysTest, TheSectionsAnalysisNeedsATabulatedFibreFraction) {
    expect_bad_input("--case beam --set fibre_volume_fraction=0.03", "fibre_volume_fraction");
}

TEST_F(CaseKeysTest, TooManyFibresForTheFill) {
    expect_bad_input("--case slump-mini-2d --set fibre_count=100000 --set fibre_max_tries=10",
                     "fibre_count");
}

} // namespace
} // namespace ecc
