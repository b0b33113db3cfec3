#pragma once
// The first time a monitored quantity reaches a threshold (t500: the spread reaches 0.5 m;
// the discharge time: the material left above the outlet falls below 0.5 % of the fill).
#include <vector>

#include "core/real.hpp"
#include "measure/measure_state.hpp"

namespace ecc {

enum class Reaching { at_least, below };

class FirstTime {
public:
    FirstTime(Real threshold, Reaching reaching) : threshold_(threshold), reaching_(reaching) {}

    // Feeds the value at time t (in increasing t); the first t it reaches the threshold stays.
    void observe(Real t, Real value) {
        const bool reached =
            reaching_ == Reaching::at_least ? value >= threshold_ : value < threshold_;
        if (time_ < 0 && reached) {
            time_ = t;
        }
    }
    bool reached() const { return time_ >= 0; }
    Real time() const { return time_; } // -1 until reached()

    // The crossing time (-1 while not reached) for a checkpoint (measure/measure_state.hpp).
    void save(std::vector<Real>& state) const { state.push_back(time_); }
    void restore(MeasureStateReader& state) { time_ = state.next(); }

private:
    Real threshold_;
    Reaching reaching_;
    Real time_ = -1;
};

} // namespace ecc
