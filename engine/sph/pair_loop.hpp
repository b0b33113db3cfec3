#pragma once
// The shape every pair loop shares: gather form, xsimd batches over neighbours. The
// solver's passes walk compact neighbour lists (for_each_neighbour: batches gathered by
// index, the last one padded); whole-grid sums walk the candidate ranges of the cells
// (for_each_candidate: batches of consecutive particles and a scalar remainder, both
// running one body template). A pass writes only its own particle a, so results do not
// depend on the number of threads; blocks of consecutive (Morton-ordered) cells run under
// TBB.
//
// Candidates beyond the support need no mask: the kernel and its gradient factor are
// exactly 0 there, and every pair term is a product with one of them.
#include <array>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "core/simd.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"

namespace ecc::pair_loop {

using Batch = simd::RealBatch;

// field[b] as a scalar, or field[b .. b + lanes) as a batch.
template <class T>
T load(const Real* field, ParticleIndex b) {
    if constexpr (std::is_same_v<T, Real>) {
        return field[b];
    } else {
        return T::load_unaligned(field + b);
    }
}
template <class T>
T load(const AlignedVector<Real>& field, ParticleIndex b) {
    return load<T>(field.data(), b);
}

// A batch of neighbours taken from a neighbour list: their indices, for gathers.
struct Gathered {
    ParticleIndex operator[](std::size_t lane) const { return first[lane]; }
    const ParticleIndex* first;
};

template <class T>
T load(const Real* field, const Gathered& b) {
    static_assert(std::is_same_v<T, Batch>);
    return simd::gather(field, b.first);
}
template <class T>
T load(const AlignedVector<Real>& field, const Gathered& b) {
    return load<T>(field.data(), b);
}

// The neighbour side of a pass in one cache line per particle: position (D), velocity
// (D), density, mass, then padding. Packed once per evaluation (positions, velocities and
// densities are fixed within one), it turns the eight gathers of a batch into eight
// loads and a register transpose (simd::load_transposed).
template <int D>
class PackedNeighbours {
public:
    static constexpr int width = 8;
    static constexpr int rho_column = 2 * D;
    static constexpr int mass_column = 2 * D + 1;
    static_assert(mass_column < width);

    void pack(const Particles& p) {
        pack_rows(p.size(), [&](std::size_t a, std::array<Real, D>& x, std::array<Real, D>& v,
                                Real& rho, Real& mass) {
            for (int d = 0; d < D; ++d) {
                x[d] = p.x[d][a];
                v[d] = p.v[d][a];
            }
            rho = p.rho[a];
            mass = p.mass[a];
        });
    }
    // Any other set of n particles (the dummy walls): fill(a, x, v, rho, mass) gives a's.
    template <class Fill>
    void pack_rows(std::size_t n, Fill&& fill) {
        rows_.resize(width * n);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t a = r.begin(); a != r.end(); ++a) {
                                  std::array<Real, D> x, v;
                                  Real rho, mass;
                                  fill(a, x, v, rho, mass);
                                  Real* row = rows_.data() + width * a;
                                  for (int d = 0; d < D; ++d) {
                                      row[d] = x[d];
                                      row[D + d] = v[d];
                                  }
                                  row[rho_column] = rho;
                                  row[mass_column] = mass;
                                  for (int k = mass_column + 1; k < width; ++k) {
                                      row[k] = 0;
                                  }
                              }
                          });
    }
    const Real* row(ParticleIndex b) const { return rows_.data() + width * std::size_t{b}; }
    const Real* rows() const { return rows_.data(); }

private:
    AlignedVector<Real> rows_;
};

// A neighbour's packed fields, for a scalar or a batch of neighbours.
template <int D, class T>
struct NeighbourFields {
    std::array<T, D> x, v;
    T rho, mass;

    // From the columns of a PackedNeighbours row: a row of Reals, or transposed batches.
    [[gnu::always_inline]] static NeighbourFields from_columns(const T* column) {
        NeighbourFields out;
        for (int d = 0; d < D; ++d) {
            out.x[d] = column[d];
            out.v[d] = column[D + d];
        }
        out.rho = column[PackedNeighbours<D>::rho_column];
        out.mass = column[PackedNeighbours<D>::mass_column];
        return out;
    }
};

// The fields of neighbour b from a set of rows of eight Reals (PackedNeighbours, the
// force pass's PackedForceTerms): Fields::from_columns of b's row, or, for a batch, of
// the eight rows transposed into columns.
template <class Fields, class Rows>
[[gnu::always_inline]] inline Fields load_row(const Rows& rows, ParticleIndex b) {
    return Fields::from_columns(rows.row(b));
}
template <class Fields, class Rows>
[[gnu::always_inline]] inline Fields load_row(const Rows& rows, const Gathered& b) {
    static_assert(Rows::width == 8);
    Batch columns[Rows::width];
    simd::load_transposed(rows.rows(), b.first, columns);
    return Fields::from_columns(columns);
}

template <class T, int D, class Neighbour>
[[gnu::always_inline]] inline NeighbourFields<D, T> load_fields(const PackedNeighbours<D>& packed,
                                                                const Neighbour& b) {
    return load_row<NeighbourFields<D, T>>(packed, b);
}

// Sum of a scalar or of a batch's lanes.
inline Real total(Real x) {
    return x;
}
inline Real total(const Batch& x) {
    return xsimd::hadd(x);
}

// Largest of a scalar or of a batch's lanes (xsimd 8.1 has no horizontal max).
inline Real largest(Real x) {
    return x;
}
inline Real largest(const Batch& x) {
    alignas(64) Real lanes[simd::lanes];
    x.store_aligned(lanes);
    Real m = lanes[0];
    for (std::size_t l = 1; l < simd::lanes; ++l) {
        m = lanes[l] > m || lanes[l] != lanes[l] ? lanes[l] : m; // NaN wins
    }
    return m;
}

// The accumulator of a pair body's lane type: `batch` for T = Batch, `scalar` for T = Real.
template <class T, class BatchSums, class ScalarSums>
auto& sums_for(BatchSums& batch, ScalarSums& scalar) {
    if constexpr (std::is_same_v<T, Real>) {
        return scalar;
    } else {
        return batch;
    }
}

// Runs body(T{}, b, shift) for every candidate b of the 3^D cells around `cell`: T = Batch
// for full batches of consecutive candidates, T = Real for the rest. shift is the periodic
// shift of b's range (CellGrid): the pair's separation is r_ab = x_a - (x_b + shift).
template <int D, class Body>
void for_each_candidate(const CellGrid<D>& grid, std::size_t cell, Body&& body) {
    constexpr ParticleIndex lanes = simd::lanes;
    grid.for_each_neighbour_range(
        cell, [&](ParticleIndex begin, ParticleIndex end, const std::array<Real, D>& shift) {
            ParticleIndex b = begin;
            for (; b + lanes <= end; b += lanes) {
                body(Batch{}, b, shift);
            }
            for (; b != end; ++b) {
                body(Real{}, b, shift);
            }
        });
}

// A distance beyond every support, m: a padding lane's periodic shift.
inline constexpr Real far_away = 1e30;

// Runs body(b, shift) for every batch b (a Gathered batch of simd::lanes entries) of the
// neighbours of particle a in `list`; shift is the periodic shift (per lane), zero
// without periodic axes. The last entries, fewer than simd::lanes, come as one batch too,
// padded with copies of a's last neighbour seen from far_away: every pair term there is
// exactly 0 (beyond the support, as above), so a body that only sums needs no mask; one
// that stores per entry stores only the batch's first start(a + 1) - (its entry) lanes.
template <int D, class Body>
void for_each_neighbour(const NeighbourList<D>& list, ParticleIndex a, Body&& body) {
    constexpr std::size_t lanes = simd::lanes;
    const std::size_t begin = list.start(a);
    const std::size_t end = list.start(a + 1);
    const ParticleIndex* index = list.indices();
    std::size_t k = begin;
    if (!list.has_shifts()) {
        const std::array<Real, D> zero{};
        for (; k + lanes <= end; k += lanes) {
            body(Gathered{index + k}, zero);
        }
    } else {
        for (; k + lanes <= end; k += lanes) {
            std::array<Batch, D> shift;
            for (int d = 0; d < D; ++d) {
                shift[d] = Batch::load_unaligned(list.shifts(d) + k);
            }
            body(Gathered{index + k}, shift);
        }
    }
    if (k == end) {
        return;
    }
    // The last entries as one batch, padded with the last neighbour seen through a shift
    // that puts it far away: beyond the support its every pair term is exactly 0.
    alignas(64) ParticleIndex tail[lanes];
    alignas(64) Real shift_lanes[D][lanes];
    for (std::size_t l = 0; l < lanes; ++l) {
        const bool real = k + l < end;
        tail[l] = index[real ? k + l : end - 1];
        for (int d = 0; d < D; ++d) {
            shift_lanes[d][l] = !real ? far_away : list.has_shifts() ? list.shifts(d)[k + l] : 0;
        }
    }
    std::array<Batch, D> shift;
    for (int d = 0; d < D; ++d) {
        shift[d] = Batch::load_aligned(shift_lanes[d]);
    }
    body(Gathered{tail}, shift);
}

// Runs per_particle(a, cell) for every particle, in parallel blocks of cells.
template <int D, class PerParticle>
void for_each_particle(const CellGrid<D>& grid, PerParticle&& per_particle) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.cell_count(), 16),
                      [&](const tbb::blocked_range<std::size_t>& cells) {
                          for (std::size_t c = cells.begin(); c != cells.end(); ++c) {
                              const IndexRange own = grid.particle_range(c);
                              for (ParticleIndex a = own.begin; a != own.end; ++a) {
                                  per_particle(a, c);
                              }
                          }
                      });
}

} // namespace ecc::pair_loop
