#pragma once
// The state a per-step measurement accumulates (a flow-stop watch, a first-time crossing,
// a running maximum, a history), as a flat list of Reals for the run's checkpoint
// (run/run_checkpoint.hpp). Each stateful measure has save(), which appends its fields
// in a fixed order, and restore(), which takes them back in that order from a
// MeasureStateReader; measures chained after one another (FlowMeasurements, add_step_observer)
// save and restore in the order they were added. Counts are saved as Reals too: they are
// small non-negative integers (far below 2^53), which a double holds exactly, so they
// round-trip bit for bit.
#include <cmath>
#include <cstddef>
#include <span>

#include "core/error.hpp"
#include "core/real.hpp"

namespace ecc {

// Reads a saved state back, front to back. Every misread throws InputError (the state does
// not match the measures restoring it: a corrupted or foreign checkpoint).
class MeasureStateReader {
public:
    explicit MeasureStateReader(std::span<const Real> state) : state_(state) {}

    Real next() {
        if (at_ == state_.size()) {
            throw InputError("the measurement state ends early");
        }
        return state_[at_++];
    }
    // A count saved as a Real: a non-negative integer no larger than what is left.
    std::size_t next_count() {
        const Real n = next();
        if (!(n >= 0) || n != std::floor(n) || n > static_cast<Real>(state_.size() - at_)) {
            throw InputError("the measurement state holds an invalid count");
        }
        return static_cast<std::size_t>(n);
    }
    // Every saved value was taken back.
    bool finished() const { return at_ == state_.size(); }

private:
    std::span<const Real> state_;
    std::size_t at_ = 0;
};

} // namespace ecc
