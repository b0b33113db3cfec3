#pragma once
// The Shepard density filter of SPHysics (model.md section 3, "Options"), applied every
// N steps: rho_a <- sum_b m_b W_ab / sum_b (m_b/rho_b) W_ab over the fluid and fibre
// neighbours b (a included). It smooths the pressure noise of weakly compressible SPH.
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

template <int D, class Kernel>
void shepard_density_filter(Particles& p, const CellGrid<D>& grid,
                            const NeighbourList<D>& neighbours, const Kernel& w,
                            AlignedVector<Real>& filtered) {
    using pair_loop::load;
    using pair_loop::total;
    filtered.resize(p.size());
    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t) {
        std::array<Real, D> xa;
        for (int d = 0; d < D; ++d) {
            xa[d] = p.x[d][a];
        }
        pair_loop::Batch mass_batch(Real(0)), volume_batch(Real(0));
        pair_loop::for_each_neighbour(
            neighbours, a, [&](const pair_loop::Gathered& b, const auto& shift) {
                using T = pair_loop::Batch;
                T r2(0);
                for (int d = 0; d < D; ++d) {
                    const T r = T(xa[d] - shift[d]) - load<T>(p.x[d], b);
                    r2 = r2 + r * r;
                }
                const T kernel = w.value(xsimd::sqrt(r2));
                const T mass = load<T>(p.mass, b);
                mass_batch = mass_batch + mass * kernel;
                volume_batch = volume_batch + mass / load<T>(p.rho, b) * kernel;
            });
        filtered[a] = total(mass_batch) / total(volume_batch);
    });
    p.rho.swap(filtered);
}

} // namespace ecc
