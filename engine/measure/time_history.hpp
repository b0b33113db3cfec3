#pragma once
// A quantity recorded against time after every step (the dam break's surge front Z(T)),
// read back by linear interpolation.
#include <algorithm>
#include <vector>

#include "core/real.hpp"
#include "measure/measure_state.hpp"

namespace ecc {

class TimeHistory {
public:
    struct Point {
        Real time;
        Real value;
    };

    // Appends the value at `time` (in increasing time).
    void record(Real time, Real value) { points_.push_back({time, value}); }
    bool empty() const { return points_.empty(); }
    Real last_time() const { return points_.back().time; } // requires !empty()

    // The value at `time`, interpolated linearly between the recorded points; before the
    // first or after the last, that point's value. Requires !empty().
    Real at(Real time) const {
        const auto it = std::lower_bound(points_.begin(), points_.end(), time,
                                         [](const Point& p, Real t) { return p.time < t; });
        if (it == points_.begin()) {
            return it->value;
        }
        if (it == points_.end()) {
            return points_.back().value;
        }
        const Point& lo = *(it - 1);
        return lo.value + (it->value - lo.value) * (time - lo.time) / (it->time - lo.time);
    }

    // The number of points (a count, exact as a Real: measure/measure_state.hpp), then
    // each point's time and value, for a checkpoint.
    void save(std::vector<Real>& state) const {
        state.push_back(static_cast<Real>(points_.size()));
        for (const Point& p : points_) {
            state.push_back(p.time);
            state.push_back(p.value);
        }
    }
    void restore(MeasureStateReader& state) {
        points_.resize(state.next_count());
        for (Point& p : points_) {
            p.time = state.next();
            p.value = state.next();
        }
    }

private:
    std::vector<Point> points_;
};

} // namespace ecc
