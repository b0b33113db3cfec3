#pragma once
// One parameter, one measurement (calibration.md, "ecc_engine calibrate"): a bracketed root
// of r(p) = (index(p) - measured) / uncertainty. Each round evaluates a few points at once
// (the runs go in parallel): the false-position estimate inside the bracket and, with room
// for more, points that cut the bracket evenly, so that the bracket shrinks by at least
// half a round even where the secant stalls.
#include <functional>
#include <string>
#include <vector>

namespace ecc::calibration {

struct Sample {
    double p = 0; // the parameter
    double r = 0; // the scaled residual there
};

struct RootResult {
    Sample best;      // the sample closest to the root (a run that was made)
    double slope = 0; // dr/dp across the final bracket
    bool converged = false;
    std::string stop; // why it stopped
};

// The scaled residuals at the given parameter values.
using ScalarEvaluate = std::function<std::vector<double>(const std::vector<double>&)>;

// `samples` must already bracket a root (two with residuals of opposite signs or zero).
// Stops when a sample has |r| <= tolerance (converged), the bracket is narrower than
// 1e-4 of p (converged: the runs cannot tell the points apart), or after `max_evaluations`
// more evaluations. `per_round` >= 1.
RootResult refine_root(const ScalarEvaluate& evaluate, std::vector<Sample> samples, int per_round,
                       double tolerance, int max_evaluations);

// The adjacent pair (by p) of `samples` whose residuals change sign, if any.
bool find_bracket(std::vector<Sample> samples, Sample& below, Sample& above);

} // namespace ecc::calibration
