#include "measure/chamber_fill.hpp"

#include <map>
#include <set>

namespace ecc {

Real mean_fill_height(const Particles& p, const std::array<Real, 2>& lower,
                      const std::array<Real, 2>& upper) {
    Real volume = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] != Kind::boundary && p.x[0][a] >= lower[0] && p.x[0][a] <= upper[0] &&
            p.x[1][a] >= lower[1] && p.x[1][a] <= upper[1]) {
            volume += p.mass[a] / p.rho[a];
        }
    }
    return volume / ((upper[0] - lower[0]) * (upper[1] - lower[1]));
}

std::size_t fibres_beyond(const Particles& p, Real x_from) {
    std::map<std::int32_t, std::pair<Real, std::size_t>> sum; // fibre -> (sum of x, particles)
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] == Kind::fibre) {
            auto& s = sum[p.fibre_id[a]];
            s.first += p.x[0][a];
            ++s.second;
        }
    }
    std::size_t beyond = 0;
    for (const auto& [fibre, s] : sum) {
        beyond += s.first / static_cast<Real>(s.second) >= x_from;
    }
    return beyond;
}

std::size_t fibres_at_bars(const Particles& p, const std::vector<std::array<Real, 2>>& centres,
                           Real radius, Real bar_top, Real reach) {
    const Real limit2 = (radius + reach) * (radius + reach);
    std::set<std::int32_t> held;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] != Kind::fibre || p.x[2][a] > bar_top) {
            continue;
        }
        for (const auto& c : centres) {
            const Real dx = p.x[0][a] - c[0], dy = p.x[1][a] - c[1];
            if (dx * dx + dy * dy < limit2) {
                held.insert(p.fibre_id[a]);
            }
        }
    }
    return held.size();
}

} // namespace ecc
