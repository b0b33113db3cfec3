// The implicit viscous step against the explicit one on a small 2D slump (issue #4): the
// `slump-mini-2d` cone (70/100/60 mm, Cross-model ECC with the default mu_0 = 1000 mu_B,
// model.md section 1) at dx = 4 mm, run twice through ecc_engine with the same keys but
// `viscosity_solver`, both in the pair form (model.md section 6: like with like). The
// final spreads must agree within 2 %, as the issue asks.
//
// The reduced case, and why (measured in Release on one thread):
// - the cone is removed after a 1 mm lift (t = 0.01 s) and the run ends at t = 0.3 s, when
//   the collapse is over (the largest speed down from 0.135 m/s at t = 0.1 s to 0.020 m/s)
//   and the base has grown from 92 mm to 118.5 mm; after it the pile creeps against the
//   plate's friction for seconds (the full case at this dx, with its fibres, implicit:
//   still 2 mm/s at t = 9 s). The explicit limit 0.1 rho dx^2 / max mu_eff is 2-4e-6 s
//   here (max mu_eff ~1e3 Pa s): 114,353 steps to t = 0.3 s (26-33 s), against 2,309
//   implicit ones (1 s). The case's 60 mm lift at 0.1 m/s takes 0.6 s before the collapse,
//   with the material under the cone slowing towards mu_0: 1.04e6 explicit steps to t = 1 s
//   (250 s; tests/validation/test_slump_agreement_full.cpp runs it);
// - no fibres: at dx = 4 mm the 30 fibres are 210 particles against 303 of mortar; they
//   keep mu_eff near mu_0 (explicit dt 3e-7 to 1e-6 s), cost 2.3x per step, and hold the
//   spread at 98 mm at t = 0.3 s, short of d0 (the two steps agree there to 0.25 %, filter off);
// - `density_filter_interval = 0`: the Shepard filter runs every N steps, so the explicit
//   run would be filtered 50x as often per second as the implicit one, and the filter
//   changes this flow (with it on, both spread faster, the explicit run most): the spreads
//   then differ by 0.5 % at t = 0.3 s but 4.7 % at 0.5 s; at mu_0 = 100 mu_B, 3.5 % at
//   0.5 s, closed to 2.5 % and 1.5 % by the implicit run at cfl 0.05 and 0.02.
// Measured here: 0.118528 m explicit, 0.118534 m implicit (5e-5 apart; 1e-5 at t = 0.5 s).
#include <gtest/gtest.h>

#include "slump_agreement_support.hpp"

namespace ecc {
namespace {

TEST(SlumpAgreement, ImplicitAndExplicitFinalSpreadsAgree) {
    const test::TempDir dir;
    const double end_time = 0.3;
    const test::SlumpPair runs =
        test::run_slump_pair(dir, "--set cone_lift_clearance=0.001", end_time);
    // The cone collapsed: the base (92 mm at t = 0) is wider than d0 by more than 10 %
    // (measured 18.5 %), so this compares a spread, not two cones at rest.
    test::expect_spreads_agree(runs, end_time, 1.1 * test::slump_mini_base_diameter);
    // The implicit step ran far beyond the explicit viscous limit (measured 50x fewer steps).
    EXPECT_GT(runs.explicit_run["steps"].get<double>(),
              10 * runs.implicit_run["steps"].get<double>());
}

} // namespace
} // namespace ecc
