#include "analysis/section_crossings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ecc::analysis {

std::vector<double> section_positions(double x_lo, double x_hi, double spacing) {
    if (!(spacing > 0.0) || !(x_hi > x_lo)) {
        throw std::invalid_argument("section_positions: need spacing > 0 and x_hi > x_lo");
    }
    // Whole slices only; the 1e-9 guards a length that is a multiple of s_x up to rounding.
    const auto slices = static_cast<std::size_t>(std::floor((x_hi - x_lo) / spacing + 1e-9));
    std::vector<double> x(slices);
    for (std::size_t i = 0; i < slices; ++i) {
        x[i] = x_lo + (static_cast<double>(i) + 0.5) * spacing;
    }
    return x;
}

std::vector<double> crossing_angles(std::span<const FibreChain> fibres, double x) {
    std::vector<double> angles;
    for (const FibreChain& fibre : fibres) {
        for (std::size_t j = 0; j + 1 < fibre.points.size(); ++j) {
            const Eigen::Vector3d& a = fibre.points[j];
            const Eigen::Vector3d& b = fibre.points[j + 1];
            if ((a.x() >= x) == (b.x() >= x)) {
                continue;
            }
            const Eigen::Vector3d d = b - a;
            angles.push_back(std::atan2(std::hypot(d.y(), d.z()), std::abs(d.x())));
        }
    }
    return angles;
}

double orientation_factor(std::span<const double> angles) {
    if (angles.empty()) {
        return 0.0;
    }
    double sum = 0.0;
    for (const double alpha : angles) {
        sum += std::cos(alpha);
    }
    return sum / static_cast<double>(angles.size());
}

std::vector<std::size_t> angle_histogram(std::span<const double> angles, int bins) {
    if (bins < 1) {
        throw std::invalid_argument("angle_histogram: bins < 1");
    }
    std::vector<std::size_t> counts(static_cast<std::size_t>(bins), 0);
    const double width = std::numbers::pi / 2.0 / bins;
    for (const double alpha : angles) {
        const auto k = static_cast<long>(std::floor(alpha / width));
        counts[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(bins) - 1))] += 1;
    }
    return counts;
}

} // namespace ecc::analysis
