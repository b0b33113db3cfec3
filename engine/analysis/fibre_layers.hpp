#pragma once
// Horizontal layers (bridging.md section 1): planes every s_z from the bottom of the
// specimen; a layer's fibre ratio = fibre particles between two adjacent planes / all fibre
// particles. The ratios sum to 1.
#include <span>
#include <vector>

#include "analysis/fibre_chain.hpp"

namespace ecc::analysis {

struct FibreLayer {
    double z_lo = 0.0;
    double z_hi = 0.0;
    double fibre_ratio = 0.0;
};

// Layers [z_lo + k s_z, z_lo + (k+1) s_z) up to z_hi (the top layer may be thinner and
// includes z = z_hi). Particles outside [z_lo, z_hi] count in the nearest end layer, so
// every fibre particle is in exactly one layer.
std::vector<FibreLayer> fibre_layers(std::span<const FibreChain> fibres, double z_lo, double z_hi,
                                     double spacing);

} // namespace ecc::analysis
