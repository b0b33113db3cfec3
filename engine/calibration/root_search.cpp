#include "calibration/root_search.hpp"

#include <algorithm>
#include <cmath>

namespace ecc::calibration {

bool find_bracket(std::vector<Sample> samples, Sample& below, Sample& above) {
    std::sort(samples.begin(), samples.end(),
              [](const Sample& a, const Sample& b) { return a.p < b.p; });
    for (std::size_t i = 1; i < samples.size(); ++i) {
        if (samples[i - 1].r * samples[i].r <= 0) {
            below = samples[i - 1];
            above = samples[i];
            return true;
        }
    }
    return false;
}

namespace {

// dr/dp at `best`: the slope there of the parabola through it and the two samples nearest
// to it (the secant with the nearest when there are only two).
double local_slope(std::vector<Sample> samples, const Sample& best) {
    std::sort(samples.begin(), samples.end(), [&](const Sample& a, const Sample& b) {
        return std::abs(a.p - best.p) < std::abs(b.p - best.p);
    });
    samples.erase(std::unique(samples.begin(), samples.end(),
                              [](const Sample& a, const Sample& b) { return a.p == b.p; }),
                  samples.end());
    if (samples.size() < 2) {
        return 0;
    }
    const double x0 = best.p, f0 = best.r, x1 = samples[1].p, f1 = samples[1].r;
    if (samples.size() == 2) {
        return (f1 - f0) / (x1 - x0);
    }
    const double x2 = samples[2].p, f2 = samples[2].r;
    return f0 * (2 * x0 - x1 - x2) / ((x0 - x1) * (x0 - x2)) +
           f1 * (x0 - x2) / ((x1 - x0) * (x1 - x2)) + f2 * (x0 - x1) / ((x2 - x0) * (x2 - x1));
}

} // namespace

RootResult refine_root(const ScalarEvaluate& evaluate, std::vector<Sample> samples, int per_round,
                       double tolerance, int max_evaluations) {
    RootResult result;
    int evaluations = 0;
    for (int round = 0;; ++round) {
        Sample a, b;
        const bool bracketed = find_bracket(samples, a, b);
        result.best = *std::min_element(samples.begin(), samples.end(), [](auto& x, auto& y) {
            return std::abs(x.r) < std::abs(y.r);
        });
        result.slope = local_slope(samples, result.best);
        if (std::abs(result.best.r) <= tolerance) {
            result.converged = true;
            result.stop = "the residual is within the tolerance";
            return result;
        }
        if (!bracketed) {
            result.stop = "the samples do not bracket a root";
            return result;
        }
        if (b.p - a.p <= 1e-4 * std::max(std::abs(a.p), std::abs(b.p))) {
            result.converged = true;
            result.stop = "the bracket is narrower than 1e-4 of the parameter";
            return result;
        }
        if (evaluations >= max_evaluations) {
            result.stop = "the evaluation limit was reached";
            return result;
        }
        std::vector<double> points;
        const double secant = a.p - a.r * (b.p - a.p) / (b.r - a.r);
        // One point a round: false position, every second round bisection (it may stall).
        if (per_round > 1 || round % 2 == 0) {
            points.push_back(
                std::clamp(secant, a.p + 1e-3 * (b.p - a.p), b.p - 1e-3 * (b.p - a.p)));
        }
        const int cuts = per_round > 1 ? per_round - 1 : (round % 2 == 0 ? 0 : 1);
        for (int k = 1; k <= cuts; ++k) {
            points.push_back(a.p + (b.p - a.p) * k / (cuts + 1));
        }
        const std::vector<double> residuals = evaluate(points);
        evaluations += static_cast<int>(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            samples.push_back({points[i], residuals[i]});
        }
    }
}

} // namespace ecc::calibration
