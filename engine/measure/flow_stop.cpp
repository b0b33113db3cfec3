#include "measure/flow_stop.hpp"

#include <algorithm>
#include <cmath>

namespace ecc {

void add_flow_stop_parameters(ParameterSchema& s) {
    const FlowStopCriterion d;
    s.real("flow_stop_speed", d.speed, "m/s",
           "the flow has stopped when the largest particle speed stays below this", 1e-9, 10.0)
        .real("flow_stop_duration", d.duration, "s",
              "for this long, after the last moving part is done; the run then ends", 0.0, 1e4);
}

FlowStopCriterion read_flow_stop_criterion(const Config& c) {
    return {c.real("flow_stop_speed"), c.real("flow_stop_duration")};
}

void record_flow_stop(const FlowStopDetector& detector, RunSummary& summary) {
    summary.indices["flow_stopped"] = detector.stopped() ? 1 : 0;
    if (detector.stopped()) {
        summary.indices["flow_stop_s"] = detector.stop_time();
    } else {
        summary.not_measured("flow_stop_s", "the flow had not stopped by the end of the run");
    }
}

Real release_time(std::span<const BoundaryPart> parts) {
    Real latest = 0;
    for (const BoundaryPart& part : parts) {
        // end_time is never only for a motion that goes on for ever: then the flow never stops.
        latest = std::max(latest, part.motion.end_time());
        if (part.motion.removal_time() != never) {
            latest = std::max(latest, part.motion.removal_time());
        }
    }
    return latest;
}

template <int D>
Real largest_speed(const Particles& p) {
    Real largest2 = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        Real v2 = 0;
        for (int d = 0; d < D; ++d) {
            v2 += p.v[d][a] * p.v[d][a];
        }
        largest2 = std::max(largest2, v2);
    }
    return std::sqrt(largest2);
}

template Real largest_speed<2>(const Particles&);
template Real largest_speed<3>(const Particles&);

} // namespace ecc
