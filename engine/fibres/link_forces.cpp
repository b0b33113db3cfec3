#include "fibres/link_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ecc {

template <int D>
void add_link_accelerations(const Particles& p, Real axial_stiffness,
                            std::array<AlignedVector<Real>*, D> dv,
                            const std::array<Real, D>& periods) {
    for (const FibreLink& link : p.links.all()) {
        std::array<Real, D> r;
        Real r2 = 0;
        for (int d = 0; d < D; ++d) {
            r[d] = p.x[d][link.j] - p.x[d][link.i];
            if (periods[d] > 0) {
                r[d] -= periods[d] * std::round(r[d] / periods[d]);
            }
            r2 += r[d] * r[d];
        }
        const Real length = std::sqrt(r2);
        const Real tension = link_tension(length, link.rest_length, axial_stiffness);
        if (tension == 0) {
            continue;
        }
        // tension > 0 implies length >= r0 > 0: r_hat is defined.
        const Real per_length = tension / length;
        const Real inverse_mass_i = 1 / p.mass[link.i];
        const Real inverse_mass_j = 1 / p.mass[link.j];
        for (int d = 0; d < D; ++d) {
            const Real force = per_length * r[d]; // on i, toward j
            (*dv[d])[link.i] += force * inverse_mass_i;
            (*dv[d])[link.j] -= force * inverse_mass_j;
        }
    }
}

template void add_link_accelerations<2>(const Particles&, Real, std::array<AlignedVector<Real>*, 2>,
                                        const std::array<Real, 2>&);
template void add_link_accelerations<3>(const Particles&, Real, std::array<AlignedVector<Real>*, 3>,
                                        const std::array<Real, 3>&);

std::optional<FibreLinkTimeStep> fibre_link_time_step(const Particles& p,
                                                      const FibreParameters& parameters) {
    if (p.links.empty()) {
        return std::nullopt;
    }
    Real mass = std::numeric_limits<Real>::infinity();
    Real rest_length = std::numeric_limits<Real>::infinity();
    for (const FibreLink& link : p.links.all()) {
        mass = std::min({mass, p.mass[link.i], p.mass[link.j]});
        rest_length = std::min(rest_length, link.rest_length);
    }
    return FibreLinkTimeStep{mass, rest_length, parameters.axial_stiffness(),
                             parameters.link_dt_coefficient};
}

} // namespace ecc
