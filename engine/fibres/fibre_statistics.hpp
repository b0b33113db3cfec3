#pragma once
// The shape of every fibre during a run (bridging.md section 1): the bending ratio
// R_f = (sum of link lengths) / initial length and the end-to-end ratio
// |r_last - r_first| / initial length (both 1 for a straight fibre at its initial length),
// computed by analysis/fibre_shape.hpp on chains that follow each fibre's links. The
// initial length of a fibre is the sum of its links' rest lengths (L_f as generated).
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/fibre_chain.hpp"
#include "analysis/fibre_shape.hpp"
#include "core/real.hpp"
#include "io/csv_table.hpp"
#include "particles/particles.hpp"

namespace ecc {

// One chain per fibre, in increasing fibre id, its points in link order (in 2D with z = 0).
struct FibreChains {
    std::vector<std::int32_t> fibre; // fibre[k] is the fibre id of chains[k]
    std::vector<analysis::FibreChain> chains;
};

// Throws std::invalid_argument if a fibre's links do not form one simple open chain.
FibreChains fibre_chains(const Particles& p);

// Means and standard deviations over the fibres (the population standard deviation,
// divided by the number of fibres); all 0 with no fibres.
struct FibreShapeStatistics {
    std::size_t fibres = 0;
    Real bending_ratio_mean = 0;
    Real bending_ratio_std = 0;
    Real end_to_end_ratio_mean = 0;
    Real end_to_end_ratio_std = 0;
};

struct FibreShapeReport {
    FibreChains fibres;
    analysis::FibreShapes shapes; // shapes.per_fibre[k] is the shape of fibres.chains[k]
    FibreShapeStatistics statistics;
};

FibreShapeReport fibre_shape_report(const Particles& p);

// The monitor columns (fibre_bending_ratio_mean, fibre_bending_ratio_std,
// fibre_end_to_end_ratio_mean, fibre_end_to_end_ratio_std) and their values, in that order.
std::vector<std::string> fibre_monitor_columns();
std::vector<Real> fibre_monitor_values(const FibreShapeStatistics& statistics);

// One row per fibre: fibre, particles, bending_ratio, end_to_end_ratio.
CsvTable fibre_shape_table(const FibreShapeReport& report);

} // namespace ecc
