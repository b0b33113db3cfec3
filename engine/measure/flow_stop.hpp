#pragma once
// When "the flow has stopped" (cases.md), one definition for every case: the largest
// speed of any mortar or fibre particle has stayed below `speed` (1 mm/s) for `duration`
// (0.5 s) of simulated time, counted only once every moving boundary part has finished its
// motion (a fill at rest behind a closed lid has not stopped flowing: it has not started).
// The stop time is the start of that quiet spell: the first time after which the largest
// speed stayed below the threshold.
#include <span>
#include <vector>

#include "boundary/motion.hpp"
#include "config/config.hpp"
#include "config/parameter_schema.hpp"
#include "core/real.hpp"
#include "io/run_summary.hpp"
#include "measure/measure_state.hpp"
#include "particles/particles.hpp"

namespace ecc {

struct FlowStopCriterion {
    Real speed = 1e-3;   // m/s
    Real duration = 0.5; // s
};

class FlowStopDetector {
public:
    // `not_before`: the time the last moving part has finished (release_time()).
    FlowStopDetector(FlowStopCriterion criterion, Real not_before)
        : criterion_(criterion), not_before_(not_before) {}

    // Feeds the largest particle speed at time t (in increasing t).
    void observe(Real t, Real max_speed) {
        if (stopped()) {
            return;
        }
        if (t < not_before_ || max_speed >= criterion_.speed) {
            quiet_since_ = -1;
            return;
        }
        if (quiet_since_ < 0) {
            quiet_since_ = t;
        }
        if (t - quiet_since_ >= criterion_.duration) {
            stop_time_ = quiet_since_;
        }
    }
    bool stopped() const { return stop_time_ >= 0; }
    Real stop_time() const { return stop_time_; } // -1 until stopped()

    // The start of the current quiet spell and the stop time (each -1 when there is none),
    // for a checkpoint (measure/measure_state.hpp); the criterion comes from the
    // configuration.
    void save(std::vector<Real>& state) const {
        state.push_back(quiet_since_);
        state.push_back(stop_time_);
    }
    void restore(MeasureStateReader& state) {
        quiet_since_ = state.next();
        stop_time_ = state.next();
    }

private:
    FlowStopCriterion criterion_;
    Real not_before_;
    Real quiet_since_ = -1;
    Real stop_time_ = -1;
};

// The keys flow_stop_speed (m/s) and flow_stop_duration (s), and reading them.
void add_flow_stop_parameters(ParameterSchema& schema);
FlowStopCriterion read_flow_stop_criterion(const Config& config);

// Indices flow_stopped (1 or 0) and, when it stopped, flow_stop_s.
void record_flow_stop(const FlowStopDetector& detector, RunSummary& summary);

// The latest time a part ends its motion or is removed (0 when every part is stationary).
Real release_time(std::span<const BoundaryPart> parts);

// The largest speed of the particles (mortar and fibre), m/s.
template <int D>
Real largest_speed(const Particles& p);

} // namespace ecc
