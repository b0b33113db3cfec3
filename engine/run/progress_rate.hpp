#pragma once

#include <cstdint>

namespace ecc {

// The rates of the run's progress line (flow_run.cpp), measured from where this process
// took over: a restarted run counts only the steps and simulated time it has covered
// itself, so its steps/s and ETA are its own, not diluted or inflated by the legs before.
class ProgressRate {
public:
    ProgressRate(double time_s, std::uint64_t steps) : start_time_s_(time_s), start_steps_(steps) {}

    double steps_per_s(std::uint64_t steps, double wall_s) const {
        return wall_s > 0 ? static_cast<double>(steps - start_steps_) / wall_s : 0.0;
    }

    // Wall seconds to t_end at the simulated-time rate so far (0 before any progress).
    double eta_s(double time_s, double t_end_s, double wall_s) const {
        const double covered = time_s - start_time_s_;
        return covered > 0 && wall_s > 0 ? (t_end_s - time_s) * wall_s / covered : 0.0;
    }

private:
    double start_time_s_;
    std::uint64_t start_steps_;
};

} // namespace ecc
