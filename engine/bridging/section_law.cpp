#include "bridging/section_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "bridging/population.hpp"

namespace ecc::bridging {

EmbeddedMeanTable::EmbeddedMeanTable(const Material& material, std::span<const double> openings,
                                     double angle_step, int embedment_cells)
    : openings_(openings.begin(), openings.end()) {
    if (!(angle_step > 0.0)) {
        throw std::invalid_argument("EmbeddedMeanTable: angle_step must be > 0");
    }
    const double right = std::numbers::pi / 2.0;
    const int intervals = std::max(1, static_cast<int>(std::lround(right / angle_step)));
    step_ = right / intervals;
    mean_force_.resize(static_cast<std::size_t>(intervals) + 1);
    tbb::parallel_for(0, intervals + 1, [&](int k) {
        mean_force_[static_cast<std::size_t>(k)] =
            mean_over_embedment(material, k * step_, embedment_cells, openings_);
    });
}

void EmbeddedMeanTable::accumulate(double theta, double weight, std::span<double> sum) const {
    if (sum.size() != openings_.size()) {
        throw std::invalid_argument("EmbeddedMeanTable::accumulate: size mismatch");
    }
    const double position = std::clamp(theta, 0.0, std::numbers::pi / 2.0) / step_;
    const std::size_t last = mean_force_.size() - 1;
    const std::size_t k = std::min(static_cast<std::size_t>(position), last == 0 ? 0 : last - 1);
    const double t = std::clamp(position - static_cast<double>(k), 0.0, 1.0);
    const std::vector<double>& lo = mean_force_[k];
    const std::vector<double>& hi = mean_force_[std::min(k + 1, last)];
    for (std::size_t i = 0; i < sum.size(); ++i) {
        sum[i] += weight * ((1.0 - t) * lo[i] + t * hi[i]);
    }
}

double fibres_per_crossing(const Material& material, double specimen_volume,
                           std::size_t simulated_fibres) {
    if (simulated_fibres == 0) {
        return 0.0;
    }
    const double real_fibres = material.volume_fraction * specimen_volume /
                               (material.fibre.area() * material.fibre.length);
    return real_fibres / static_cast<double>(simulated_fibres);
}

std::vector<double> section_stress(const EmbeddedMeanTable& table,
                                   std::span<const double> crossing_angles,
                                   double fibres_per_crossing, double area) {
    std::vector<double> stress(table.openings().size(), 0.0);
    for (const double alpha : crossing_angles) {
        table.accumulate(alpha, fibres_per_crossing / area, stress);
    }
    return stress;
}

} // namespace ecc::bridging
