#include "calibration/least_squares.hpp"

#include <cmath>
#include <limits>

namespace ecc::calibration {

namespace {

Eigen::MatrixXd finite_difference_jacobian(const VectorEvaluate& evaluate, const Eigen::VectorXd& p,
                                           const Eigen::VectorXd& r, const Eigen::VectorXd& lower,
                                           const Eigen::VectorXd& upper, double step_fraction) {
    const Eigen::Index n = p.size();
    std::vector<Eigen::VectorXd> points;
    std::vector<double> steps;
    for (Eigen::Index k = 0; k < n; ++k) {
        double h = step_fraction * (upper[k] - lower[k]);
        if (p[k] + h > upper[k]) {
            h = -h;
        }
        Eigen::VectorXd q = p;
        q[k] += h;
        points.push_back(q);
        steps.push_back(h);
    }
    const std::vector<Eigen::VectorXd> rs = evaluate(points);
    Eigen::MatrixXd J(r.size(), n);
    for (Eigen::Index k = 0; k < n; ++k) {
        J.col(k) = (rs[static_cast<std::size_t>(k)] - r) / steps[static_cast<std::size_t>(k)];
    }
    return J;
}

Eigen::VectorXd standard_errors(const Eigen::MatrixXd& J) {
    const Eigen::MatrixXd normal = J.transpose() * J;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(normal);
    if (!lu.isInvertible()) {
        return Eigen::VectorXd::Constant(J.cols(), std::numeric_limits<double>::infinity());
    }
    return lu.inverse().diagonal().cwiseSqrt();
}

} // namespace

LeastSquaresResult bounded_least_squares(const VectorEvaluate& evaluate, Eigen::VectorXd start,
                                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                         double tolerance, double difference_step,
                                         int max_evaluations) {
    LeastSquaresResult result;
    result.p = start.cwiseMax(lower).cwiseMin(upper);
    result.r = evaluate({result.p}).front();
    result.evaluations = 1;
    double lambda = 1e-2;
    bool fresh_jacobian = false;
    const Eigen::VectorXd range = upper - lower;
    while (true) {
        if (result.r.cwiseAbs().maxCoeff() <= tolerance) {
            result.converged = true;
            result.stop = "every residual is within the tolerance";
            break;
        }
        if (result.evaluations + result.p.size() + 1 > max_evaluations) {
            result.stop = "the evaluation limit was reached";
            break;
        }
        if (!fresh_jacobian) {
            result.jacobian = finite_difference_jacobian(evaluate, result.p, result.r, lower, upper,
                                                         difference_step);
            result.evaluations += static_cast<int>(result.p.size());
            fresh_jacobian = true;
        }
        const Eigen::MatrixXd& J = result.jacobian;
        Eigen::MatrixXd A = J.transpose() * J;
        A.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
        const Eigen::VectorXd step = A.ldlt().solve(-J.transpose() * result.r);
        const Eigen::VectorXd trial = (result.p + step).cwiseMax(lower).cwiseMin(upper);
        if (((trial - result.p).cwiseAbs().array() <= 1e-4 * range.array()).all()) {
            result.converged = true;
            result.stop = "the step is below 1e-4 of every parameter's range";
            break;
        }
        const Eigen::VectorXd r_trial = evaluate({trial}).front();
        ++result.evaluations;
        if (r_trial.squaredNorm() < result.r.squaredNorm()) {
            result.p = trial;
            result.r = r_trial;
            lambda = std::max(lambda / 3, 1e-7);
            fresh_jacobian = false;
        } else {
            lambda *= 4;
        }
    }
    if (!fresh_jacobian) { // the standard errors take the Jacobian at the fit itself
        result.jacobian =
            finite_difference_jacobian(evaluate, result.p, result.r, lower, upper, difference_step);
        result.evaluations += static_cast<int>(result.p.size());
    }
    result.standard_error = standard_errors(result.jacobian);
    return result;
}

} // namespace ecc::calibration
