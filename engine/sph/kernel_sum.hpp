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
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/real.hpp"
#include "core/simd.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"

namespace ecc {

namespace detail {

// Runs body(cell) over all cells in parallel blocks of consecutive (Morton) cells.
template <int D, class Body>
void for_each_cell(const CellGrid<D>& grid, Body&& body) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.cell_count(), 64),
                      [&](const tbb::blocked_range<std::size_t>& cells) {
                          for (std::size_t c = cells.begin(); c != cells.end(); ++c) {
                              body(c);
                          }
                      });
}

template <int D>
Real squared_distance(const Particles& p, ParticleIndex a, ParticleIndex b) {
    Real r2 = 0;
    for (int d = 0; d < D; ++d) {
        const Real dx = p.x[d][a] - p.x[d][b];
        r2 += dx * dx;
    }
    return r2;
}

} // namespace detail

template <int D, class Kernel>
void kernel_sum_scalar(const Particles& p, const CellGrid<D>& grid, const Kernel& w,
                       std::span<const Real> volume, std::span<Real> sum) {
    detail::for_each_cell(grid, [&](std::size_t cell) {
        const IndexRange own = grid.particle_range(cell);
        for (ParticleIndex a = own.begin; a != own.end; ++a) {
            Real s = 0;
            grid.for_each_neighbour_range(cell, [&](ParticleIndex begin, ParticleIndex end) {
                for (ParticleIndex b = begin; b != end; ++b) {
                    s += volume[b] * w.value(std::sqrt(detail::squared_distance<D>(p, a, b)));
                }
            });
            sum[a] = s;
        }
    });
}

template <int D, class Kernel>
void kernel_sum_simd(const Particles& p, const CellGrid<D>& grid, const Kernel& w,
                     std::span<const Real> volume, std::span<Real> sum) {
    using Batch = simd::RealBatch;
    constexpr ParticleIndex lanes = simd::lanes;
    detail::for_each_cell(grid, [&](std::size_t cell) {
        const IndexRange own = grid.particle_range(cell);
        for (ParticleIndex a = own.begin; a != own.end; ++a) {
            Batch xa[D];
            for (int d = 0; d < D; ++d) {
                xa[d] = Batch(p.x[d][a]);
            }
            Batch s_batch(Real(0));
            Real s_tail = 0;
            grid.for_each_neighbour_range(cell, [&](ParticleIndex begin, ParticleIndex end) {
                ParticleIndex b = begin;
                for (; b + lanes <= end; b += lanes) {
                    Batch r2(Real(0));
                    for (int d = 0; d < D; ++d) {
                        const Batch dx = xa[d] - Batch::load_unaligned(&p.x[d][b]);
                        r2 = xsimd::fma(dx, dx, r2);
                    }
                    // W is exactly 0 beyond the support, so out-of-range lanes add nothing.
                    s_batch = xsimd::fma(Batch::load_unaligned(&volume[b]),
                                         w.value(xsimd::sqrt(r2)), s_batch);
                }
                for (; b != end; ++b) {
                    s_tail += volume[b] * w.value(std::sqrt(detail::squared_distance<D>(p, a, b)));
                }
            });
            sum[a] = xsimd::hadd(s_batch) + s_tail;
        }
    });
}

} // namespace ecc
