#include "analysis/fibre_shape.hpp"

#include <stdexcept>

namespace ecc::analysis {

FibreShape fibre_shape(const FibreChain& fibre) {
    if (!(fibre.initial_length > 0.0) || fibre.points.empty()) {
        throw std::invalid_argument("fibre_shape: a fibre needs points and initial_length > 0");
    }
    double contour = 0.0;
    for (std::size_t j = 0; j + 1 < fibre.points.size(); ++j) {
        contour += (fibre.points[j + 1] - fibre.points[j]).norm();
    }
    const double end_to_end = (fibre.points.back() - fibre.points.front()).norm();
    return {contour / fibre.initial_length, end_to_end / fibre.initial_length};
}

FibreShapes fibre_shapes(std::span<const FibreChain> fibres) {
    FibreShapes shapes;
    shapes.per_fibre.reserve(fibres.size());
    for (const FibreChain& fibre : fibres) {
        shapes.per_fibre.push_back(fibre_shape(fibre));
        shapes.mean_bending_ratio += shapes.per_fibre.back().bending_ratio;
        shapes.mean_end_to_end_ratio += shapes.per_fibre.back().end_to_end_ratio;
    }
    if (!fibres.empty()) {
        shapes.mean_bending_ratio /= static_cast<double>(fibres.size());
        shapes.mean_end_to_end_ratio /= static_cast<double>(fibres.size());
    }
    return shapes;
}

} // namespace ecc::analysis
