#pragma once
// Shape of each fibre (bridging.md section 1): bending ratio R_f = (sum of link lengths) /
// initial length and end-to-end ratio |r_last - r_first| / initial length; a straight fibre at
// its initial length has both equal to 1.
#include <span>
#include <vector>

#include "analysis/fibre_chain.hpp"

namespace ecc::analysis {

struct FibreShape {
    double bending_ratio = 0.0;
    double end_to_end_ratio = 0.0;
};

struct FibreShapes {
    std::vector<FibreShape> per_fibre;
    double mean_bending_ratio = 0.0;    // 0 with no fibres
    double mean_end_to_end_ratio = 0.0; // 0 with no fibres
};

FibreShape fibre_shape(const FibreChain& fibre);
FibreShapes fibre_shapes(std::span<const FibreChain> fibres);

} // namespace ecc::analysis
