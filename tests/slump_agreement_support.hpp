#pragma once
// The implicit-against-explicit slump comparison of tests/verification/
// test_slump_agreement.cpp (cone removed at once, t = 0.3 s) and tests/validation/
// test_slump_agreement_full.cpp (the case's own lift, t = 1 s): `slump-mini-2d` at dx = 4 mm,
// no fibres, no density filter (the reasons are in the short form's header), run twice
// through ecc_engine with the same keys but `viscosity_solver`, both in the pair form, both
// on the weakly compressible step (the two viscous steps are compared, not the pressures).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "engine_run_support.hpp"

namespace ecc::test {

inline constexpr double slump_mini_base_diameter = 0.1; // d0 of slump-mini-2d

struct SlumpPair {
    nlohmann::json explicit_run, implicit_run;
};

// Both runs, with `settings` (extra --set keys) and t_end = end_time.
inline SlumpPair run_slump_pair(const TempDir& dir, const std::string& settings, double end_time) {
    auto run = [&](const std::string& solver) {
        const auto out = dir / solver;
        const Command c =
            run_engine(dir, fmt::format("--case slump-mini-2d --set dx=0.004 --set fibre_count=0"
                                        " --set pressure_solver=weakly_compressible"
                                        " --set density_filter_interval=0 {} --set t_end={}"
                                        " --set viscous_form=pair --set viscosity_solver={}"
                                        " --threads 1 --out '{}'",
                                        settings, end_time, solver, out.string()));
        EXPECT_EQ(c.exit_status, 0) << c.err;
        return read_summary(out);
    };
    return {run("explicit"), run("implicit")};
}

// Both runs ended well at end_time with a spread beyond least_spread, the implicit one with
// no failed solve, and their final spreads agree within 2 % (the figure).
inline void expect_spreads_agree(const SlumpPair& runs, double end_time, double least_spread) {
    for (const nlohmann::json* run : {&runs.explicit_run, &runs.implicit_run}) {
        // "ok": no particle through a wall or out of the domain, no instability.
        ASSERT_EQ((*run)["status"], "ok");
        EXPECT_NEAR((*run)["simulated_time_s"].get<double>(), end_time, 1e-3);
        EXPECT_GT((*run)["indices"]["spread_m"].get<double>(), least_spread);
    }
    EXPECT_EQ(runs.implicit_run["indices"]["cg_failures"].get<double>(), 0);
    const double spread_explicit = runs.explicit_run["indices"]["spread_m"].get<double>();
    const double spread_implicit = runs.implicit_run["indices"]["spread_m"].get<double>();
    EXPECT_LT(std::abs(spread_implicit / spread_explicit - 1), 0.02)
        << "implicit " << spread_implicit << " m, explicit " << spread_explicit << " m";
}

} // namespace ecc::test
