// The implicit viscous step against the explicit one on the small 2D slump with the case's
// own cone lift (issue #4; the short form is tests/verification/test_slump_agreement.cpp,
// which removes the cone at once): `slump-mini-2d` (Cross-model ECC, mu_0 = 1000 mu_B,
// model.md section 1) at dx = 4 mm, the cone lifted its full 60 mm at 0.1 m/s and removed
// at t = 0.6 s, run to t = 1 s, twice through ecc_engine with the same keys but
// `viscosity_solver`, both in the pair form. The spreads must agree within 2 %.
//
// This one adds the lifted cone, a moving wall whose friction the implicit step takes into
// its solve, and the release of the material it held. During the lift the material under
// the cone slows towards rest, max mu_eff rises towards mu_0 and the explicit step falls
// to 0.4-1e-6 s: 1,042,424 steps (250 s of one core) against 8,001 implicit ones
// (3 s). No fibres and no density filter, for the reasons the short form gives.
// Measured: 0.134628 m explicit, 0.134658 m implicit (2e-4 apart). Label validation.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "engine_run_support.hpp"

namespace ecc {
namespace {

constexpr double cone_base_diameter = 0.1; // d0 of slump-mini-2d
constexpr double end_time = 1.0;

nlohmann::json run_slump(const test::TempDir& dir, const std::string& solver) {
    const auto run = dir / solver;
    const test::Command c =
        test::run_engine(dir, fmt::format("--case slump-mini-2d --set dx=0.004 --set fibre_count=0"
                                          " --set density_filter_interval=0 --set t_end={}"
                                          " --set viscous_form=pair --set viscosity_solver={}"
                                          " --threads 1 --out '{}'",
                                          end_time, solver, run.string()));
    EXPECT_EQ(c.exit_status, 0) << c.err;
    return test::read_summary(run);
}

TEST(SlumpAgreementFull, ImplicitAndExplicitSpreadsAgreeAfterTheLift) {
    const test::TempDir dir;
    const nlohmann::json explicit_run = run_slump(dir, "explicit");
    const nlohmann::json implicit_run = run_slump(dir, "implicit");
    for (const nlohmann::json* run : {&explicit_run, &implicit_run}) {
        // "ok": no particle through a wall or out of the domain, no instability.
        ASSERT_EQ((*run)["status"], "ok");
        EXPECT_NEAR((*run)["simulated_time_s"].get<double>(), end_time, 1e-3);
        // The material spread: the base (92 mm at t = 0) wider than d0 by more than 20 %
        // (measured 34.6 %).
        EXPECT_GT((*run)["indices"]["spread_m"].get<double>(), 1.2 * cone_base_diameter);
    }
    EXPECT_EQ(implicit_run["indices"]["cg_failures"].get<double>(), 0);
    const double spread_explicit = explicit_run["indices"]["spread_m"].get<double>();
    const double spread_implicit = implicit_run["indices"]["spread_m"].get<double>();
    EXPECT_LT(std::abs(spread_implicit / spread_explicit - 1), 0.02)
        << "implicit " << spread_implicit << " m, explicit " << spread_explicit << " m";
}

} // namespace
} // namespace ecc
