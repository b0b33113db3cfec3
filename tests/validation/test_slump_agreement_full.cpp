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
#include <gtest/gtest.h>

#include "slump_agreement_support.hpp"

namespace ecc {
namespace {

TEST(SlumpAgreementFull, ImplicitAndExplicitSpreadsAgreeAfterTheLift) {
    const test::TempDir dir;
    const double end_time = 1.0;
    // The material spread: the base (92 mm at t = 0) wider than d0 by more than 20 %
    // (measured 34.6 %).
    test::expect_spreads_agree(test::run_slump_pair(dir, "", end_time), end_time,
                               1.2 * test::slump_mini_base_diameter);
}

} // namespace
} // namespace ecc
