#include "fibres/fibre_statistics.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "io/particle_snapshot.hpp"

namespace ecc {

FibreChains fibre_chains(const Particles& p) {
    std::map<std::int32_t, Real> initial_length; // the sum of the rest lengths, in link order
    for (const FibreLink& link : p.links.all()) {
        initial_length[p.fibre_id[link.i]] += link.rest_length;
    }
    // fibre_polylines gives one polyline per fibre that is a simple chain, in increasing
    // fibre id, and one per link for a fibre that is not.
    FibreChains result;
    for (const std::vector<ParticleIndex>& line : fibre_polylines(p)) {
        const std::int32_t fibre = p.fibre_id[line.front()];
        if (!result.fibre.empty() && result.fibre.back() == fibre) {
            throw std::invalid_argument("fibre_chains: the links of fibre " +
                                        std::to_string(fibre) + " are not one simple chain");
        }
        result.fibre.push_back(fibre);
        analysis::FibreChain& chain = result.chains.emplace_back();
        chain.initial_length = initial_length.at(fibre);
        chain.points.reserve(line.size());
        for (const ParticleIndex a : line) {
            chain.points.emplace_back(p.x[0][a], p.x[1][a], p.dimension() == 3 ? p.x[2][a] : 0);
        }
    }
    return result;
}

namespace {

// Population standard deviation about `mean`.
template <class Member>
Real standard_deviation(const std::vector<analysis::FibreShape>& shapes, Member member, Real mean) {
    if (shapes.empty()) {
        return 0;
    }
    Real sum2 = 0;
    for (const analysis::FibreShape& s : shapes) {
        const Real deviation = s.*member - mean;
        sum2 += deviation * deviation;
    }
    return std::sqrt(sum2 / static_cast<Real>(shapes.size()));
}

} // namespace

FibreShapeReport fibre_shape_report(const Particles& p) {
    FibreShapeReport report;
    report.fibres = fibre_chains(p);
    report.shapes = analysis::fibre_shapes(report.fibres.chains);

    FibreShapeStatistics& s = report.statistics;
    const auto& per_fibre = report.shapes.per_fibre;
    s.fibres = per_fibre.size();
    s.bending_ratio_mean = report.shapes.mean_bending_ratio;
    s.end_to_end_ratio_mean = report.shapes.mean_end_to_end_ratio;
    s.bending_ratio_std =
        standard_deviation(per_fibre, &analysis::FibreShape::bending_ratio, s.bending_ratio_mean);
    s.end_to_end_ratio_std = standard_deviation(per_fibre, &analysis::FibreShape::end_to_end_ratio,
                                                s.end_to_end_ratio_mean);
    return report;
}

std::vector<std::string> fibre_monitor_columns() {
    return {"fibre_bending_ratio_mean", "fibre_bending_ratio_std", "fibre_end_to_end_ratio_mean",
            "fibre_end_to_end_ratio_std"};
}

std::vector<Real> fibre_monitor_values(const FibreShapeStatistics& s) {
    return {s.bending_ratio_mean, s.bending_ratio_std, s.end_to_end_ratio_mean,
            s.end_to_end_ratio_std};
}

CsvTable fibre_shape_table(const FibreShapeReport& report) {
    CsvTable table({"fibre", "particles", "bending_ratio", "end_to_end_ratio"});
    for (std::size_t k = 0; k < report.fibres.chains.size(); ++k) {
        const analysis::FibreShape& shape = report.shapes.per_fibre[k];
        table.add_row({static_cast<double>(report.fibres.fibre[k]),
                       static_cast<double>(report.fibres.chains[k].points.size()),
                       shape.bending_ratio, shape.end_to_end_ratio});
    }
    return table;
}

} // namespace ecc
