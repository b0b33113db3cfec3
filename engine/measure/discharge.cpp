#include "measure/discharge.hpp"

namespace ecc {

template <int D>
Real fraction_above(const Particles& p, Real plane) {
    Real above = 0, total = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (p.kind[a] == Kind::boundary) {
            continue;
        }
        total += p.mass[a];
        if (p.x[D - 1][a] > plane) {
            above += p.mass[a];
        }
    }
    return total > 0 ? above / total : 0;
}

Real mean_downward_speed(const Particles& p, const std::array<Real, 3>& lower,
                         const std::array<Real, 3>& upper) {
    Real sum = 0;
    std::size_t count = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        bool inside = p.kind[a] != Kind::boundary;
        for (int d = 0; d < 3 && inside; ++d) {
            inside = p.x[d][a] >= lower[d] && p.x[d][a] <= upper[d];
        }
        if (inside) {
            sum -= p.v[2][a];
            ++count;
        }
    }
    return count > 0 ? sum / static_cast<Real>(count) : 0;
}

template Real fraction_above<2>(const Particles&, Real);
template Real fraction_above<3>(const Particles&, Real);

} // namespace ecc
