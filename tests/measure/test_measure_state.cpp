// The checkpointed state of the per-step measures (measure/measure_state.hpp): each
// measure, saved part way through a run and restored into a fresh one, goes on exactly
// as the original, where a fresh one without the state would not; a damaged state is
// refused; observers chained with add_step_observer save and restore in their order.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/first_time.hpp"
#include "measure/flow_stop.hpp"
#include "measure/measure_state.hpp"
#include "measure/running_maximum.hpp"
#include "measure/time_history.hpp"
#include "run/flow_run.hpp"

namespace ecc {
namespace {

// `fresh` restored from what `original` saved.
template <class Measure>
Measure restored(const Measure& original, Measure fresh) {
    std::vector<Real> state;
    original.save(state);
    MeasureStateReader reader(state);
    fresh.restore(reader);
    EXPECT_TRUE(reader.finished());
    return fresh;
}

TEST(MeasureState, FlowStopWatchGoesOnFromItsQuietSpell) {
    const FlowStopCriterion criterion{1e-3, 0.5};
    FlowStopDetector original(criterion, 0.2);
    // Moving until t = 0.6, then quiet: the spell starts at t = 0.65.
    auto speed_at = [](int k) { return k <= 12 ? 0.1 : 1e-4; };
    for (int k = 0; k <= 20; ++k) { // to t = 1.0, inside the spell
        original.observe(0.05 * k, speed_at(k));
    }
    ASSERT_FALSE(original.stopped());
    FlowStopDetector copy = restored(original, FlowStopDetector(criterion, 0.2));
    FlowStopDetector without_state(criterion, 0.2);
    for (int k = 21; k <= 40; ++k) {
        original.observe(0.05 * k, speed_at(k));
        copy.observe(0.05 * k, speed_at(k));
        without_state.observe(0.05 * k, speed_at(k));
        EXPECT_EQ(copy.stopped(), original.stopped()) << k;
        EXPECT_EQ(copy.stop_time(), original.stop_time()) << k; // exact: the same doubles
    }
    EXPECT_DOUBLE_EQ(original.stop_time(), 0.65);
    EXPECT_DOUBLE_EQ(without_state.stop_time(), 1.05); // its spell starts at the restart
    // Once stopped, the restored watch stays stopped at the same time.
    const FlowStopDetector stopped = restored(original, FlowStopDetector(criterion, 0.2));
    EXPECT_TRUE(stopped.stopped());
    EXPECT_EQ(stopped.stop_time(), original.stop_time());
}

TEST(MeasureState, FirstTimeKeepsItsCrossing) {
    FirstTime original(0.5, Reaching::at_least);
    original.observe(0.1, 0.3);
    original.observe(0.2, 0.6);
    FirstTime copy = restored(original, FirstTime(0.5, Reaching::at_least));
    FirstTime without_state(0.5, Reaching::at_least);
    for (FirstTime* t : {&original, &copy, &without_state}) {
        t->observe(0.3, 0.7);
    }
    EXPECT_TRUE(copy.reached());
    EXPECT_EQ(copy.time(), original.time());
    EXPECT_EQ(original.time(), 0.2);
    EXPECT_EQ(without_state.time(), 0.3);
    // Not reached yet: restored as not reached.
    EXPECT_FALSE(restored(FirstTime(2, Reaching::below), FirstTime(2, Reaching::below)).reached());
}

TEST(MeasureState, RunningMaximumKeepsItsLargest) {
    RunningMaximum original(0);
    original.observe(0.4);
    original.observe(0.9);
    RunningMaximum copy = restored(original, RunningMaximum(0));
    original.observe(0.5);
    copy.observe(0.5);
    EXPECT_EQ(copy.value(), original.value());
    EXPECT_EQ(copy.value(), 0.9);
}

TEST(MeasureState, TimeHistoryKeepsEveryPoint) {
    TimeHistory original;
    for (int k = 0; k <= 50; ++k) {
        original.record(0.01 * k, std::sin(0.3 * k) + 0.1 * k);
    }
    TimeHistory copy = restored(original, TimeHistory{});
    for (int k = 51; k <= 80; ++k) {
        original.record(0.01 * k, std::sin(0.3 * k));
        copy.record(0.01 * k, std::sin(0.3 * k));
    }
    EXPECT_EQ(copy.last_time(), original.last_time());
    for (Real t = -0.1; t < 0.9; t += 0.0037) { // before, across and after the points
        EXPECT_EQ(copy.at(t), original.at(t)) << t;
    }
    EXPECT_TRUE(restored(TimeHistory{}, TimeHistory{}).empty());
}

TEST(MeasureState, DamagedStateIsRefused) {
    const std::vector<Real> short_state = {0.1};
    MeasureStateReader reader(short_state);
    FlowStopDetector watch({1e-3, 0.5}, 0);
    EXPECT_THROW(watch.restore(reader), InputError); // two values needed, one there
    for (const Real bad_count : {-1.0, 2.5, 3.0}) {  // 3 > the two values left
        const std::vector<Real> state = {bad_count, 0.1, 1.0};
        MeasureStateReader counts(state);
        TimeHistory history;
        EXPECT_THROW(history.restore(counts), InputError) << bad_count;
    }
    const std::vector<Real> longer = {0.2, 0.7};
    MeasureStateReader extra(longer);
    FirstTime t(1, Reaching::at_least);
    t.restore(extra);
    EXPECT_FALSE(extra.finished()); // the checkpoint reader refuses what is left over
}

// Observers chained on FlowMeasurements (never called here: only their state hooks).
void add_observer(FlowMeasurements<2>& m, RunningMaximum& measure) {
    add_step_observer<2>(
        m, [](const FlowSolver<2>&) {},
        [&measure](std::vector<Real>& state) { measure.save(state); },
        [&measure](MeasureStateReader& state) { measure.restore(state); });
}

TEST(MeasureState, ChainedObserversSaveAndRestoreInTheirOrder) {
    RunningMaximum first(1), second(2);
    FlowMeasurements<2> m;
    add_observer(m, first);
    add_observer(m, second);
    ASSERT_TRUE(m.after_step && m.save_state && m.restore_state);
    std::vector<Real> state;
    m.save_state(state);
    EXPECT_EQ(state, (std::vector<Real>{1, 2}));
    const std::vector<Real> saved = {5, 7};
    MeasureStateReader reader(saved);
    m.restore_state(reader);
    EXPECT_TRUE(reader.finished());
    EXPECT_EQ(first.value(), 5);
    EXPECT_EQ(second.value(), 7);
}

TEST(MeasureState, AnObserverWithoutStateHooksLeavesTheChainUnrestorable) {
    RunningMaximum measure(0);
    FlowMeasurements<2> m;
    m.after_step = [](const FlowSolver<2>&) {}; // an observer that cannot be restored
    add_observer(m, measure);
    EXPECT_TRUE(m.after_step);
    EXPECT_FALSE(m.save_state);
    EXPECT_FALSE(m.restore_state); // the restart refuses the case (run/run_checkpoint.hpp)
}

} // namespace
} // namespace ecc
