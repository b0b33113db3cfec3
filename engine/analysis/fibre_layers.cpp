#include "analysis/fibre_layers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ecc::analysis {

std::vector<FibreLayer> fibre_layers(std::span<const FibreChain> fibres, double z_lo, double z_hi,
                                     double spacing) {
    if (!(spacing > 0.0) || !(z_hi > z_lo)) {
        throw std::invalid_argument("fibre_layers: need spacing > 0 and z_hi > z_lo");
    }
    // The 1e-9 keeps a height that is a multiple of s_z up to rounding from a sliver layer.
    const auto count = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil((z_hi - z_lo) / spacing - 1e-9)));
    std::vector<FibreLayer> layers(count);
    for (std::size_t k = 0; k < count; ++k) {
        layers[k].z_lo = z_lo + static_cast<double>(k) * spacing;
        layers[k].z_hi = std::min(z_hi, z_lo + static_cast<double>(k + 1) * spacing);
    }
    std::vector<std::size_t> particles(count, 0);
    std::size_t total = 0;
    for (const FibreChain& fibre : fibres) {
        for (const Eigen::Vector3d& p : fibre.points) {
            const auto k = static_cast<long>(std::floor((p.z() - z_lo) / spacing));
            particles[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(count) - 1))] +=
                1;
            ++total;
        }
    }
    for (std::size_t k = 0; k < count && total > 0; ++k) {
        layers[k].fibre_ratio = static_cast<double>(particles[k]) / static_cast<double>(total);
    }
    return layers;
}

} // namespace ecc::analysis
