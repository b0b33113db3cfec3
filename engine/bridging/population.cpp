#include "bridging/population.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "bridging/inclined_fibre.hpp"

namespace ecc::bridging {

std::vector<double> uniform_openings(double max_opening, std::size_t points) {
    if (points < 2 || !(max_opening > 0.0)) {
        throw std::invalid_argument("uniform_openings: need max_opening > 0 and >= 2 points");
    }
    std::vector<double> openings(points);
    for (std::size_t k = 0; k < points; ++k) {
        openings[k] = max_opening * static_cast<double>(k) / static_cast<double>(points - 1);
    }
    return openings;
}

std::vector<double> default_openings() {
    return uniform_openings(2.5e-3, 2501);
}

Peak curve_peak(std::span<const double> openings, std::span<const double> stress) {
    const auto top = std::max_element(stress.begin(), stress.end());
    if (top == stress.end()) {
        return {};
    }
    return {*top, openings[static_cast<std::size_t>(top - stress.begin())]};
}

std::vector<double> mean_over_embedment(const Material& material, double theta, int embedment_cells,
                                        std::span<const double> openings) {
    if (embedment_cells < 1) {
        throw std::invalid_argument("mean_over_embedment: embedment_cells < 1");
    }
    const double cell = material.fibre.length / 2.0 / embedment_cells;
    std::vector<double> mean(openings.size(), 0.0);
    for (int k = 0; k < embedment_cells; ++k) {
        const std::vector<double> force =
            fibre_force_curve(material, theta, (k + 0.5) * cell, openings);
        for (std::size_t i = 0; i < mean.size(); ++i) {
            mean[i] += force[i];
        }
    }
    for (double& value : mean) {
        value /= embedment_cells;
    }
    return mean;
}

BridgingCurve random_population_law(const Material& material, AngleDensity density,
                                    AngleRange range, const Quadrature& quadrature,
                                    std::span<const double> openings) {
    if (quadrature.angle_cells < 1 || !(range.max > range.min)) {
        throw std::invalid_argument("random_population_law: empty angle quadrature");
    }
    const int cells = quadrature.angle_cells;
    const double width = (range.max - range.min) / cells;
    std::vector<std::vector<double>> per_angle(static_cast<std::size_t>(cells));
    tbb::parallel_for(0, cells, [&](int k) {
        const double theta = range.min + (k + 0.5) * width;
        per_angle[static_cast<std::size_t>(k)] =
            mean_over_embedment(material, theta, quadrature.embedment_cells, openings);
    });
    // Fibres per unit crack area: V_f / A_f = 4 V_f / (pi d_f^2).
    const double fibres_per_area = material.volume_fraction / material.fibre.area();
    BridgingCurve curve;
    curve.opening.assign(openings.begin(), openings.end());
    curve.stress.assign(openings.size(), 0.0);
    for (int k = 0; k < cells; ++k) { // fixed order: the result does not depend on threads
        const double lo = range.min + k * width;
        const double weight =
            angle_probability(density, range, lo, k + 1 == cells ? range.max : lo + width);
        const std::vector<double>& force = per_angle[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < force.size(); ++i) {
            curve.stress[i] += fibres_per_area * weight * force[i];
        }
    }
    const Peak peak = curve_peak(curve.opening, curve.stress);
    curve.peak_stress = peak.stress;
    curve.opening_at_peak = peak.opening;
    return curve;
}

} // namespace ecc::bridging
