// The points of a sweep (calibration.md, "ecc_engine sweep") and its table: the factorial
// and zipped orders, the directory names, the refusals, and the CSV's cells.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sweep/sweep_plan.hpp"
#include "sweep/sweep_table.hpp"

namespace ecc::sweep {
namespace {

TEST(SweepPlan, FactorialVariesTheLastKeyFastest) {
    const auto points =
        make_points({parse_variable("tau_B=100,200"), parse_variable("mu_B=5,17,25")}, false);
    ASSERT_EQ(points.size(), 6u);
    EXPECT_EQ(points[0].name, "000-tau_B=100-mu_B=5");
    EXPECT_EQ(points[1].name, "001-tau_B=100-mu_B=17");
    EXPECT_EQ(points[3].name, "003-tau_B=200-mu_B=5");
    EXPECT_EQ(points[5].assignments(), (std::vector<std::string>{"tau_B=200", "mu_B=25"}));
}

TEST(SweepPlan, ZipPairsTheListsElementWise) {
    const auto points =
        make_points({parse_variable("tau_B=100,200"), parse_variable("mu_B=5,17")}, true);
    ASSERT_EQ(points.size(), 2u);
    EXPECT_EQ(points[1].assignments(), (std::vector<std::string>{"tau_B=200", "mu_B=17"}));
}

TEST(SweepPlan, NamesAreSafeDirectoryNamesNumberedToTheCount) {
    std::string many = "seed=0";
    for (int i = 1; i < 1000; ++i) {
        many += ',';
        many += std::to_string(i);
    }
    const auto points = make_points({parse_variable(many)}, false);
    EXPECT_EQ(points.back().name, "999-seed=999");
    EXPECT_EQ(make_points({parse_variable("out=a/b c")}, false)[0].name, "000-out=a_b_c");
    EXPECT_EQ(make_points({parse_variable("out=a/b c")}, false)[0].assignments()[0], "out=a/b c");
}

TEST(SweepPlan, RefusesWhatCannotBeAPlan) {
    EXPECT_THROW(parse_variable("tau_B"), InputError);
    EXPECT_THROW(parse_variable("=1,2"), InputError);
    EXPECT_THROW(parse_variable("tau_B=1,,2"), InputError);
    EXPECT_THROW(make_points({}, false), InputError);
    EXPECT_THROW(make_points({parse_variable("a=1"), parse_variable("a=2")}, false), InputError);
    EXPECT_THROW(make_points({parse_variable("a=1,2"), parse_variable("b=1")}, true), InputError);
}

TEST(SweepTable, EveryIndexOfAnyRowIsAColumnAndTextIsQuoted) {
    const Row first{"000-a=1", {"1"}, "ok", {{"spread_m", 0.25}, {"t500_s", std::nullopt}}, 2.5};
    const Row second{"001-a=2", {"2"}, "stopped: speed, at step 3", {{"Gamma", 1.5}}, std::nullopt};
    EXPECT_EQ(table_csv({"a"}, {first, second}),
              "run,a,status,Gamma,spread_m,t500_s,wall_time_s\n"
              "000-a=1,1,ok,,0.25,,2.5\n"
              "001-a=2,2,\"stopped: speed, at step 3\",1.5,,,\n");
    EXPECT_EQ(table_csv({"a"}, {row_from_json(to_json(first))}), table_csv({"a"}, {first}));
}

} // namespace
} // namespace ecc::sweep
