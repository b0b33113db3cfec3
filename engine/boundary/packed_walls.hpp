#pragma once
// The boundary particles as the wall loops read them (boundary/wall_force.hpp's
// WallPoint): position, velocity, normal, tangents, spacings and the acting flag in rows
// of eight Reals, 2 rows a particle in 2D (11 values) and 3 in 3D (20 values), each row
// set one cache line per particle. A fluid particle's wall neighbours come from a
// neighbour list (neighbours/neighbour_list.hpp), so a batch of them is eight scattered
// boundary particles: from these rows it costs 2-3 loads per lane and register
// transposes (simd::load_transposed) instead of a gather for each of the 11-20 fields.
// Packed once per evaluation (the walls move with their parts between evaluations).
#include <array>
#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "boundary/boundary_particles.hpp"
#include "boundary/wall_force.hpp"
#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "core/simd.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

template <int D>
class PackedWalls {
public:
    static constexpr int width = 8;
    // Columns: position, velocity, normal, the D - 1 tangents (D each), the spacings
    // (spacing_slot order), acting.
    static constexpr int position_column = 0;
    static constexpr int velocity_column = D;
    static constexpr int normal_column = 2 * D;
    static constexpr int tangent_column = 3 * D;
    static constexpr int spacing_column = tangent_column + (D - 1) * D;
    static constexpr int acting_column = spacing_column + 2 * (D - 1);
    static constexpr int columns = acting_column + 1;
    static constexpr int row_sets = (columns + width - 1) / width;

    // One of the row sets (columns width * set ...), as pair_loop::load_row reads rows.
    struct RowSet {
        static constexpr int width = PackedWalls::width;
        const Real* row(ParticleIndex b) const { return data + width * std::size_t{b}; }
        const Real* rows() const { return data; }
        const Real* data;
    };

    void pack(const BoundaryParticles& walls) {
        for (auto& set : rows_) {
            set.resize(width * walls.size());
        }
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, walls.size(), 4096),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t k = r.begin(); k != r.end(); ++k) {
                                  pack_one(walls, k);
                              }
                          });
    }

    RowSet row_set(int set) const { return RowSet{rows_[set].data()}; }

private:
    void pack_one(const BoundaryParticles& walls, std::size_t k) {
        std::array<Real, width * row_sets> value{};
        for (int d = 0; d < D; ++d) {
            value[position_column + d] = walls.x[d][k];
            value[velocity_column + d] = walls.v[d][k];
            value[normal_column + d] = walls.normal[d][k];
            value[tangent_column + d] = walls.tangent1[d][k];
            if constexpr (D == 3) {
                value[tangent_column + D + d] = walls.tangent2[d][k];
            }
        }
        for (int s = 0; s < 2 * (D - 1); ++s) {
            value[spacing_column + s] = walls.spacing[s][k];
        }
        value[acting_column] = walls.acting[k];
        for (int set = 0; set < row_sets; ++set) {
            for (int c = 0; c < width; ++c) {
                rows_[set][width * k + c] = value[width * set + c];
            }
        }
    }

    std::array<AlignedVector<Real>, row_sets> rows_;
};

// Boundary particle k (T = Real, k an index) or a batch of them (T = pair_loop::Batch, k
// a pair_loop::Gathered batch) from its rows.
template <int D, class T, class Neighbour>
[[gnu::always_inline]] inline WallPoint<D, T> load_wall_point(const PackedWalls<D>& walls,
                                                              const Neighbour& k) {
    using Packed = PackedWalls<D>;
    struct Columns { // one row set's columns
        std::array<T, Packed::width> value;
        [[gnu::always_inline]] static Columns from_columns(const T* column) {
            Columns out;
            for (int c = 0; c < Packed::width; ++c) {
                out.value[c] = column[c];
            }
            return out;
        }
    };
    std::array<T, Packed::width * Packed::row_sets> column;
    for (int set = 0; set < Packed::row_sets; ++set) {
        const auto part = pair_loop::load_row<Columns>(walls.row_set(set), k);
        for (int c = 0; c < Packed::width; ++c) {
            column[Packed::width * set + c] = part.value[c];
        }
    }
    WallPoint<D, T> point;
    for (int d = 0; d < D; ++d) {
        point.position[d] = column[Packed::position_column + d];
        point.velocity[d] = column[Packed::velocity_column + d];
        point.normal[d] = column[Packed::normal_column + d];
        for (int j = 0; j < D - 1; ++j) {
            point.tangent[j][d] = column[Packed::tangent_column + D * j + d];
        }
    }
    for (int s = 0; s < 2 * (D - 1); ++s) {
        point.spacing[s] = column[Packed::spacing_column + s];
    }
    point.acting = column[Packed::acting_column];
    return point;
}

// Boundary particle (or batch) k seen through a neighbour list entry's periodic shift:
// the image at x_k + shift, so that r_ak = x_a - (x_k + shift) (CellGrid's convention).
template <int D, class T, class Neighbour, class Shift>
[[gnu::always_inline]] inline WallPoint<D, T> wall_image(const PackedWalls<D>& walls,
                                                         const Neighbour& k, const Shift& shift) {
    WallPoint<D, T> point = load_wall_point<D, T>(walls, k);
    for (int d = 0; d < D; ++d) {
        point.position[d] = point.position[d] + T(shift[d]);
    }
    return point;
}

} // namespace ecc
