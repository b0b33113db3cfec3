// The progress line's steps/s and ETA count what this process has run, also after a
// restart (where the solver's step count and time carry the earlier legs).
#include <gtest/gtest.h>

#include "run/progress_rate.hpp"

namespace ecc {
namespace {

TEST(ProgressRate, AFreshRunCountsAllItsSteps) {
    const ProgressRate rate(0.0, 0);
    EXPECT_DOUBLE_EQ(rate.steps_per_s(500, 10.0), 50.0);
    // 1 simulated second in 10 wall seconds, 4 to go: 40 s.
    EXPECT_DOUBLE_EQ(rate.eta_s(1.0, 5.0, 10.0), 40.0);
}

TEST(ProgressRate, ARestartedRunCountsOnlyTheStepsItTookItself) {
    // Restarted at step 67,016, t = 2 s; 10 s later at step 67,416, t = 2.01 s.
    const ProgressRate rate(2.0, 67016);
    EXPECT_DOUBLE_EQ(rate.steps_per_s(67416, 10.0), 40.0);
    // 0.01 simulated s per 10 wall s: the remaining 13.49 s take 13,490 s.
    EXPECT_NEAR(rate.eta_s(2.01, 15.5, 10.0), 13490.0, 1e-6);
}

TEST(ProgressRate, BeforeAnyProgressTheRatesAreZeroNotInfinite) {
    const ProgressRate rate(2.0, 100);
    EXPECT_EQ(rate.steps_per_s(100, 0.0), 0.0);
    EXPECT_EQ(rate.eta_s(2.0, 15.5, 5.0), 0.0);
}

} // namespace
} // namespace ecc
