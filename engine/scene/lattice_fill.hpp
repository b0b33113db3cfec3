#pragma once
// Filling a region with fluid particles (model.md section 3): a square/cubic lattice of
// spacing dx, particles at the lattice cell centres, density hydrostatic from the fill's
// top, rho = rho0 (1 + rho0 g (z_top - z)/B)^(1/7), and mass m = rho dx^d (so every particle
// starts with the volume dx^d).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/machine_memory.hpp"
#include "core/real.hpp"
#include "particles/particles.hpp"
#include "sph/equation_of_state.hpp"

namespace ecc {

// Adds the lattice over the box [lower, upper] (cells that fit whole), keeping the
// points where `inside` is true (all, if empty). Returns how many were added. Throws
// InputError naming dx, before allocating, when the lattice alone would not fit in the
// machine's memory (core/machine_memory.hpp).
template <int D>
std::size_t add_lattice_fill(Particles& p, const std::array<Real, D>& lower,
                             const std::array<Real, D>& upper, Real dx, Real fill_top,
                             const TaitEquationOfState& eos, Real gravity,
                             const std::function<bool(const std::array<Real, D>&)>& inside = {}) {
    std::array<long, D> count;
    double cells = 1;
    for (int d = 0; d < D; ++d) {
        count[d] = std::max(0L, static_cast<long>(std::floor((upper[d] - lower[d]) / dx + 1e-9)));
        cells *= static_cast<double>(count[d]);
    }
    const double needed = cells * bytes_per_particle(D), machine = physical_memory_bytes();
    if (needed > machine) {
        throw InputError(fmt::format("dx = {}: the fill alone would be {:.3g} particles, about {} "
                                     "of memory; this machine has {} (raise dx)",
                                     dx, cells, format_bytes(needed), format_bytes(machine)));
    }
    const auto total = static_cast<long>(cells);
    std::size_t added = 0;
    for (long k = 0; k < total; ++k) {
        std::array<Real, D> x;
        long rest = k;
        for (int d = 0; d < D; ++d) {
            x[d] = lower[d] + (static_cast<Real>(rest % count[d]) + 0.5) * dx;
            rest /= count[d];
        }
        if (inside && !inside(x)) {
            continue;
        }
        const Real rho = eos.hydrostatic_density(fill_top - x[D - 1], gravity);
        p.add(Kind::mortar, x, rho, rho * std::pow(dx, D));
        ++added;
    }
    return added;
}

} // namespace ecc
