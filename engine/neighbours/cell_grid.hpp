#pragma once
// The neighbour structure: a uniform cell grid whose cells are numbered in Morton order,
// and the particles sorted by cell, so that every cell is a contiguous index range and
// the 9 (2D) or 27 (3D) cells around a cell are a few contiguous ranges.
//
// Geometry. The grid covers the box [lower, upper] with cubic cells of edge
// support + skin (support = 2h), ceil(extent / edge) cells per axis (at least one).
// Particles outside the box are clamped into the edge cells: the neighbour search stays
// exact for them (clamping never separates two cells that were adjacent), it only gets
// slower if many particles pile up there. Detecting particles that leave the domain is
// the solver's job, not the grid's. A non-finite coordinate lands in cell 0 of its axis.
//
// Cell numbering. A cell's index is its rank in Morton order. The Morton code space is
// padded to a power of two per axis, so the grid keeps a table rank[linear cell index]
// (computed once): the sort key of a particle is the rank of its cell, and the key
// range is exactly the number of cells.
//
// Build (build()): key per particle, stable parallel counting sort (counting_sort.hpp),
// Particles::reorder with the permutation (every field and the fibre links), cell
// ranges. The result does not depend on the number of threads.
//
// Rebuild criterion (needs_rebuild()). The grid was built at positions r0. A pair within
// the support now, |ra - rb| <= 2h, was at |r0a - r0b| <= 2h + |ra - r0a| + |rb - r0b|
// at the build; if every particle has moved less than skin / 2 since, that is less than
// 2h + skin = one cell edge, so b's build cell is still adjacent to a's (or the same)
// and the pair is still found. The neighbour structure stays valid, without re-sorting,
// as long as the largest displacement since the build is below skin / 2.
//
// Default skin: 0.02 * support (default_skin_fraction; the case key neighbour_skin
// overrides it). The solver's pair loops walk neighbour lists of the pairs within
// support + skin (neighbour_list.hpp), built with every grid build, so the skin is paid
// (1 + skin / support)^Dim in every pass (+6 % in 3D at 0.02, +33 % at 0.1). It buys
// fewer re-sorts and list builds, and those are cheap: bench_neighbours measures a
// 1e6-particle re-sort at ~15-50 ms on 2 threads, and a list build is two distance-only
// walks over the cells' candidates, while a step makes four full passes. How long a skin
// lasts: with the acoustic limit (dt = 0.2 h / c, flow speed below c / 10) a particle
// moves at most 0.02 h a step, so a 0.04 h skin (0.02 h of allowed displacement) lasts
// at least about one step at the fastest flow and thousands under the explicit viscous
// limit or near flow stop.
//
// Periodic axes. An axis may be periodic with period upper - lower (Poiseuille and Couette
// channels): it gets floor(period / (support + skin)) cells (at least 3, so that no cell
// is its own neighbour twice) of edge period / count, and the cells at its two ends are
// neighbours. A neighbour range across the period comes with its shift s: the image of b
// near a is x_b + s, so pair loops use r_ab = x_a - (x_b + s). Particles are expected in
// [lower, upper) on that axis when the grid is built (the solver wraps them then); in
// between they may drift out by less than skin / 2 and are clamped into the end cells,
// which keeps every pair found with the right shift.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "neighbours/counting_sort.hpp"
#include "neighbours/neighbour_ranges.hpp"
#include "particles/particles.hpp"

namespace ecc {

using CellIndex = std::uint32_t;

inline constexpr Real default_skin_fraction = 0.02;

inline Real default_neighbour_skin(Real support) {
    return default_skin_fraction * support;
}

template <int Dim>
class CellGrid {
    static_assert(Dim == 2 || Dim == 3, "CellGrid: dimension must be 2 or 3");

public:
    using Point = std::array<Real, Dim>;

    // support = 2h. Throws std::invalid_argument for an empty or inverted box, a
    // non-positive support, a negative skin, a grid too large to index, or a periodic axis
    // shorter than three cell edges.
    CellGrid(const Point& lower, const Point& upper, Real support, Real skin,
             const std::array<bool, Dim>& periodic = {});

    Real support() const { return support_; }
    Real skin() const { return skin_; }
    // The cell edge on the non-periodic axes (periodic axes: period / cells, at least this).
    Real cell_edge() const { return edge_; }
    const std::array<bool, Dim>& periodic() const { return periodic_; }
    // The period of a periodic axis (upper - lower); 0 on the other axes.
    Real period(int axis) const { return periodic_[axis] ? period_[axis] : 0; }
    const Point& periods() const { return period_; } // period(d) for every axis
    const std::array<CellIndex, Dim>& cells_per_axis() const { return cells_per_axis_; }
    std::size_t cell_count() const { return cell_count_; }

    // The cell (Morton rank) that holds a position, after clamping into the box.
    CellIndex cell_containing(const Point& position) const;

    // Sorts the particles by cell (their reorder()), records the cell ranges and the
    // positions for needs_rebuild(). `Sortable` is Particles or BoundaryParticles: anything
    // with dimension(), size(), per-axis position arrays x[d] and reorder(order). Throws if
    // the dimension does not match.
    template <class Sortable>
    void build(Sortable& particles) {
        check_particles(particles.dimension(), particles.size());
        sort_by_cell(positions_of(particles), particles.size());
        particles.reorder(order_);
        record_build_positions(positions_of(particles), particles.size());
    }
    bool built() const { return built_size_ != not_built; }

    // True if the grid was never built, the particle count changed, or some particle has
    // moved at least skin / 2 since the last build (see the criterion above).
    template <class Sortable>
    bool needs_rebuild(const Sortable& particles) const {
        return particles.dimension() != Dim ||
               moved_since_build(positions_of(particles), particles.size());
    }

    // --- Queries; valid after build(), until the next one. A pair loop runs a
    // tbb::parallel_for over blocks of consecutive cells (blocked_range over
    // 0 .. cell_count()): consecutive Morton cells are close in space and in memory. ---

    // The particles of a cell, in index order of the last build.
    IndexRange particle_range(std::size_t cell) const {
        return {cell_start_[cell], cell_start_[cell + 1]};
    }
    // cell_start()[c] .. cell_start()[c + 1] is cell c; size cell_count() + 1.
    std::span<const ParticleIndex> cell_start() const { return cell_start_; }
    // The cell particle a was sorted into (O(log cells)).
    CellIndex cell_of(ParticleIndex a) const;
    // The permutation of the last build: the particle now at index i was at order[i].
    std::span<const ParticleIndex> last_order() const { return order_; }
    // The positions of the last build along one axis (what needs_rebuild() measures from).
    std::span<const Real> build_positions(int axis) const { return build_position_[axis]; }

    // Calls f(begin, end, shift) for each maximal contiguous range of particles in the
    // 3^Dim cells around `cell` (itself included) that share one periodic shift (a Point,
    // zero without periodic axes), in increasing index order within each shift; the
    // ranges are disjoint and non-empty. Every particle within the support of a particle
    // of `cell` is in them, while needs_rebuild() is false.
    template <class F>
    void for_each_neighbour_range(std::size_t cell, F&& f) const {
        ParticleIndex begin = 0;
        ParticleIndex end = 0;
        std::uint8_t shift = no_shift;
        for (std::size_t k = run_start_[cell]; k != run_start_[cell + 1]; ++k) {
            const ParticleIndex b = cell_start_[runs_[k].first];
            const ParticleIndex e = cell_start_[runs_[k].end];
            if (b == end && runs_[k].shift == shift) {
                end = e; // abuts the open range (an empty run leaves it as it is)
                continue;
            }
            if (begin != end) {
                f(begin, end, shifts_[shift]);
            }
            begin = b;
            end = e;
            shift = runs_[k].shift;
        }
        if (begin != end) {
            f(begin, end, shifts_[shift]);
        }
    }
    // The ranges of for_each_neighbour_range, without their shifts.
    NeighbourRanges<Dim> neighbour_ranges(std::size_t cell) const;

private:
    // Cells first .. end - 1 (Morton ranks) are all neighbours of one cell, seen through
    // the periodic shift shifts_[shift].
    struct CellRun {
        CellIndex first;
        CellIndex end;
        std::uint8_t shift;
    };
    // Shift codes: sum over axes of (s_d + 1) 3^d for s_d in {-1, 0, 1} periods.
    static constexpr std::uint8_t no_shift = Dim == 2 ? 4 : 13;
    static constexpr std::size_t not_built = ~std::size_t{0};

    using Positions = std::array<const Real*, Dim>;
    template <class Sortable>
    static Positions positions_of(const Sortable& particles) {
        Positions x;
        for (int d = 0; d < Dim; ++d) {
            x[d] = particles.x[d].data();
        }
        return x;
    }
    void check_particles(int dimension, std::size_t n) const;
    void sort_by_cell(const Positions& x, std::size_t n);
    void record_build_positions(const Positions& x, std::size_t n);
    bool moved_since_build(const Positions& x, std::size_t n) const;
    CellIndex axis_cell(int axis, Real coordinate) const;
    std::vector<CellIndex> build_rank_table();
    void build_neighbour_runs(const std::vector<CellIndex>& linear_of_rank);

    Point lower_;
    std::array<bool, Dim> periodic_;
    Point period_;
    std::array<Point, Dim == 2 ? 9 : 27> shifts_{};
    Real support_;
    Real skin_;
    Real edge_;
    Point inverse_axis_edge_;
    std::array<CellIndex, Dim> cells_per_axis_;
    std::size_t cell_count_;

    std::vector<CellIndex> rank_of_linear_; // linear index x + nx * (y + ny * z) -> rank
    std::vector<std::uint32_t> run_start_;  // runs of cell c: runs_[run_start_[c] ..]
    std::vector<CellRun> runs_;

    std::vector<std::uint32_t> keys_;
    std::vector<ParticleIndex> order_;
    std::vector<ParticleIndex> cell_start_;
    CountingSort sort_;
    std::array<AlignedVector<Real>, Dim> build_position_;
    std::size_t built_size_ = not_built;
};

extern template class CellGrid<2>;
extern template class CellGrid<3>;

} // namespace ecc
