#pragma once
// Several parameters (calibration.md, "ecc_engine calibrate"): bounded Levenberg-Marquardt
// on the residuals r_i = (index_i(p) - measured_i) / uncertainty_i. The Jacobian is by
// forward differences, its columns evaluated together (one run each, in parallel); a step
// is clipped into the bounds. The standard errors come from (J^T J)^-1, the covariance of
// the fit for residuals scaled by their uncertainties.
#include <functional>
#include <string>
#include <vector>

// GCC 12's false -Wmaybe-uninitialized inside its avx512fintrin.h, as Eigen's AVX-512
// packets inline there (the _mm512_undefined_* idiom: see core/simd.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop

namespace ecc::calibration {

// The residual vectors at the given parameter vectors.
using VectorEvaluate =
    std::function<std::vector<Eigen::VectorXd>(const std::vector<Eigen::VectorXd>&)>;

struct LeastSquaresResult {
    Eigen::VectorXd p;              // the fit
    Eigen::VectorXd r;              // its scaled residuals
    Eigen::MatrixXd jacobian;       // dr_i/dp_k at the fit (scaled residuals)
    Eigen::VectorXd standard_error; // of each parameter; infinite where J^T J is singular
    bool converged = false;
    std::string stop;
    int evaluations = 0; // parameter vectors evaluated
};

// `tolerance`: converged when every |r_i| <= tolerance, or a step moves every parameter by
// less than 1e-4 of its range. `difference_step`: the forward-difference step, a fraction
// of each parameter's range (taken backwards at the upper bound). The Jacobian of the
// result is the one at the fit (its columns may come after `max_evaluations`).
LeastSquaresResult bounded_least_squares(const VectorEvaluate& evaluate, Eigen::VectorXd start,
                                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                         double tolerance, double difference_step,
                                         int max_evaluations);

} // namespace ecc::calibration
