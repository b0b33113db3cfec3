#pragma once
// The largest value a monitored quantity has taken over the run (the V-funnel's largest
// outlet speed, sampled after every step).
#include <algorithm>
#include <vector>

#include "core/real.hpp"
#include "measure/measure_state.hpp"

namespace ecc {

class RunningMaximum {
public:
    // `initial`: the value before the first observation (and the floor of the maximum).
    explicit RunningMaximum(Real initial) : value_(initial) {}

    void observe(Real value) { value_ = std::max(value_, value); }
    Real value() const { return value_; }

    // The maximum so far, for a checkpoint (measure/measure_state.hpp).
    void save(std::vector<Real>& state) const { state.push_back(value_); }
    void restore(MeasureStateReader& state) { value_ = state.next(); }

private:
    Real value_;
};

} // namespace ecc
