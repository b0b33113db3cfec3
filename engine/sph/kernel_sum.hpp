#pragma once
// The kernel sum S_a = sum_b V_b W_ab over every particle b within the support of a, a
// itself included (model.md section 3, the Shepard correction's denominator), with
// V_b = m_b / rho_b. Gather form: each particle sums over its neighbours and writes only
// its own result, so the outcome does not depend on the number of threads.
//
// Two versions of one loop: kernel_sum_scalar (one neighbour at a time) and
// kernel_sum_simd (xsimd batches of neighbours over each contiguous neighbour range,
// scalar remainder). Both visit the same candidates; they differ only in summation
// order, i.e. by round-off.
#include <array>
#include <span>

#include "core/real.hpp"
#include "core/simd.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

namespace detail {

template <int D>
Real squared_distance(const Particles& p, ParticleIndex a, ParticleIndex b,
                      const std::array<Real, D>& shift) {
    Real r2 = 0;
    for (int d = 0; d < D; ++d) {
        const Real dx = p.x[d][a] - (p.x[d][b] + shift[d]);
        r2 += dx * dx;
    }
    return r2;
}

} // namespace detail

template <int D, class Kernel>
void kernel_sum_scalar(const Particles& p, const CellGrid<D>& grid, const Kernel& w,
                       std::span<const Real> volume, std::span<Real> sum) {
    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t cell) {
        Real s = 0;
        grid.for_each_neighbour_range(cell, [&](ParticleIndex begin, ParticleIndex end,
                                                const std::array<Real, D>& shift) {
            for (ParticleIndex b = begin; b != end; ++b) {
                s += volume[b] * w.value(std::sqrt(detail::squared_distance<D>(p, a, b, shift)));
            }
        });
        sum[a] = s;
    });
}

template <int D, class Kernel>
void kernel_sum_simd(const Particles& p, const CellGrid<D>& grid, const Kernel& w,
                     std::span<const Real> volume, std::span<Real> sum) {
    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t cell) {
        pair_loop::Batch s_batch(Real(0));
        Real s_scalar = 0;
        pair_loop::for_each_candidate(grid, cell, [&](auto t, ParticleIndex b, const auto& shift) {
            using T = decltype(t);
            T r2(0);
            for (int d = 0; d < D; ++d) {
                const T dx = T(p.x[d][a] - shift[d]) - pair_loop::load<T>(p.x[d], b);
                r2 = r2 + dx * dx;
            }
            // W is exactly 0 beyond the support, so candidates outside it add nothing.
            auto& s = pair_loop::sums_for<T>(s_batch, s_scalar);
            s = s + pair_loop::load<T>(volume.data(), b) * w.value(xsimd::sqrt(r2));
        });
        sum[a] = pair_loop::total(s_batch) + s_scalar;
    });
}

} // namespace ecc
