#include "neighbours/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include "neighbours/morton.hpp"

namespace ecc {

namespace {

// Beyond this the per-cell tables (rank, neighbour runs: ~100 bytes a cell) get
// unreasonable, and a support that small against the box is a configuration error.
constexpr std::size_t max_cells = std::size_t{1} << 27;

constexpr std::size_t particle_grain = 16384;
constexpr std::size_t cell_grain = 4096;

template <int Dim>
std::uint64_t morton_code(const std::array<CellIndex, Dim>& c) {
    if constexpr (Dim == 2) {
        return morton_encode_2d(c[0], c[1]);
    } else {
        return morton_encode_3d(c[0], c[1], c[2]);
    }
}

template <int Dim>
std::array<CellIndex, Dim> coordinates_of_linear(std::size_t linear,
                                                 const std::array<CellIndex, Dim>& n) {
    std::array<CellIndex, Dim> c{};
    for (int d = 0; d < Dim; ++d) {
        c[d] = static_cast<CellIndex>(linear % n[d]);
        linear /= n[d];
    }
    return c;
}

template <int Dim>
std::size_t linear_of_coordinates(const std::array<CellIndex, Dim>& c,
                                  const std::array<CellIndex, Dim>& n) {
    std::size_t linear = 0;
    for (int d = Dim - 1; d >= 0; --d) {
        linear = linear * n[d] + c[d];
    }
    return linear;
}

} // namespace

template <int Dim>
CellGrid<Dim>::CellGrid(const Point& lower, const Point& upper, Real support, Real skin,
                        const std::array<bool, Dim>& periodic)
    : lower_(lower), periodic_(periodic), period_{}, support_(support), skin_(skin),
      edge_(support + skin) {
    if (!(support > 0) || !(skin >= 0) || !std::isfinite(edge_)) {
        throw std::invalid_argument("CellGrid: support must be positive and skin non-negative");
    }
    constexpr int axis_bits = Dim == 2 ? morton_bits_2d : morton_bits_3d;
    const Real max_axis_cells = std::ldexp(Real{1}, std::min(axis_bits, 31));
    cell_count_ = 1;
    for (int d = 0; d < Dim; ++d) {
        const Real extent = upper[d] - lower[d];
        if (!std::isfinite(lower[d]) || !std::isfinite(upper[d]) || !(extent >= 0)) {
            throw std::invalid_argument("CellGrid: the box must have upper >= lower, finite");
        }
        Real cells = std::max(Real{1}, std::ceil(extent / edge_));
        if (periodic_[d]) {
            period_[d] = extent;
            cells = std::floor(extent / edge_);
            if (cells < 3) {
                throw std::invalid_argument(
                    "CellGrid: a periodic axis must be at least three cell edges (3 (2h + "
                    "skin)) long");
            }
        }
        if (cells > max_axis_cells || cell_count_ * cells > max_cells) {
            throw std::invalid_argument("CellGrid: more than " + std::to_string(max_cells) +
                                        " cells; the support is too small for the box");
        }
        cells_per_axis_[d] = static_cast<CellIndex>(cells);
        inverse_axis_edge_[d] = periodic_[d] ? cells / extent : 1 / edge_;
        cell_count_ *= cells_per_axis_[d];
    }
    for (std::size_t code = 0; code < shifts_.size(); ++code) {
        std::size_t rest = code;
        for (int d = 0; d < Dim; ++d, rest /= 3) {
            shifts_[code][d] = (static_cast<Real>(rest % 3) - 1) * period_[d];
        }
    }
    build_neighbour_runs(build_rank_table());
    cell_start_.assign(cell_count_ + 1, 0);
}

// Sorts the cells by Morton code (the codes are distinct, so any sort gives one order).
template <int Dim>
std::vector<CellIndex> CellGrid<Dim>::build_rank_table() {
    std::vector<std::pair<std::uint64_t, CellIndex>> code_of_linear(cell_count_);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cell_count_, cell_grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t l = r.begin(); l != r.end(); ++l) {
                              const auto c = coordinates_of_linear<Dim>(l, cells_per_axis_);
                              code_of_linear[l] = {morton_code<Dim>(c), static_cast<CellIndex>(l)};
                          }
                      });
    tbb::parallel_sort(code_of_linear.begin(), code_of_linear.end());
    std::vector<CellIndex> linear_of_rank(cell_count_);
    rank_of_linear_.resize(cell_count_);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cell_count_, cell_grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t k = r.begin(); k != r.end(); ++k) {
                              linear_of_rank[k] = code_of_linear[k].second;
                              rank_of_linear_[code_of_linear[k].second] = static_cast<CellIndex>(k);
                          }
                      });
    return linear_of_rank;
}

// For every cell, its 3^Dim neighbour cells (those inside the grid, or across a periodic
// axis with their shift) as runs of consecutive ranks with one shift; the grid is fixed,
// so this is done once and a query only looks the runs' particle ranges up in cell_start_.
template <int Dim>
void CellGrid<Dim>::build_neighbour_runs(const std::vector<CellIndex>& linear_of_rank) {
    constexpr int max_neighbours = Dim == 2 ? 9 : 27;
    struct Neighbour {
        std::uint8_t shift;
        CellIndex rank;
        bool operator>(const Neighbour& o) const {
            return shift != o.shift ? shift > o.shift : rank > o.rank;
        }
    };
    // Writes the runs of `rank` to out (if given) and returns how many there are.
    auto runs_of = [&](std::size_t rank, CellRun* out) {
        const auto centre = coordinates_of_linear<Dim>(linear_of_rank[rank], cells_per_axis_);
        std::array<Neighbour, max_neighbours> found{};
        int count = 0;
        for (int k = 0; k < max_neighbours; ++k) {
            std::array<CellIndex, Dim> c = centre;
            bool inside = true;
            int code = k;
            int shift = 0;
            for (int d = 0, weight = 1; d < Dim; ++d, code /= 3, weight *= 3) {
                std::int64_t coordinate = std::int64_t{centre[d]} + code % 3 - 1;
                const std::int64_t n = cells_per_axis_[d];
                int wrap = 0; // the neighbour's image lies one period below (-1) or above (+1)
                if (periodic_[d] && coordinate < 0) {
                    coordinate += n;
                    wrap = -1;
                } else if (periodic_[d] && coordinate >= n) {
                    coordinate -= n;
                    wrap = 1;
                }
                inside = inside && coordinate >= 0 && coordinate < n;
                c[d] = static_cast<CellIndex>(coordinate);
                shift += (wrap + 1) * weight;
            }
            if (inside) { // insertion into the sorted (shift, rank) list (at most 27)
                const Neighbour nb{static_cast<std::uint8_t>(shift),
                                   rank_of_linear_[linear_of_coordinates<Dim>(c, cells_per_axis_)]};
                int slot = count++;
                for (; slot > 0 && found[slot - 1] > nb; --slot) {
                    found[slot] = found[slot - 1];
                }
                found[slot] = nb;
            }
        }
        std::uint32_t runs = 0;
        for (int k = 0; k < count; ++k) {
            if (k > 0 && found[k].shift == found[k - 1].shift &&
                found[k].rank == found[k - 1].rank + 1) {
                if (out) {
                    out[runs - 1].end = found[k].rank + 1;
                }
                continue;
            }
            if (out) {
                out[runs] = {found[k].rank, found[k].rank + 1, found[k].shift};
            }
            ++runs;
        }
        return runs;
    };

    run_start_.assign(cell_count_ + 1, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cell_count_, cell_grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t c = r.begin(); c != r.end(); ++c) {
                              run_start_[c + 1] = runs_of(c, nullptr);
                          }
                      });
    for (std::size_t c = 0; c != cell_count_; ++c) {
        run_start_[c + 1] += run_start_[c];
    }
    runs_.resize(run_start_[cell_count_]);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cell_count_, cell_grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t c = r.begin(); c != r.end(); ++c) {
                              runs_of(c, runs_.data() + run_start_[c]);
                          }
                      });
}

template <int Dim>
CellIndex CellGrid<Dim>::axis_cell(int axis, Real coordinate) const {
    // min/max in this order also send NaN to cell 0.
    const Real t =
        std::max(Real{0}, std::min((coordinate - lower_[axis]) * inverse_axis_edge_[axis],
                                   Real(cells_per_axis_[axis] - 1)));
    return static_cast<CellIndex>(t);
}

template <int Dim>
CellIndex CellGrid<Dim>::cell_containing(const Point& position) const {
    std::array<CellIndex, Dim> c;
    for (int d = 0; d < Dim; ++d) {
        c[d] = axis_cell(d, position[d]);
    }
    return rank_of_linear_[linear_of_coordinates<Dim>(c, cells_per_axis_)];
}

template <int Dim>
void CellGrid<Dim>::check_particles(int dimension, std::size_t n) const {
    if (dimension != Dim) {
        throw std::invalid_argument("CellGrid::build: particles of another dimension");
    }
    if (n > std::size_t{std::numeric_limits<ParticleIndex>::max()}) {
        throw std::invalid_argument("CellGrid::build: too many particles for 32-bit indices");
    }
}

template <int Dim>
void CellGrid<Dim>::sort_by_cell(const Positions& x, std::size_t n) {
    keys_.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, particle_grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              std::size_t linear = 0;
                              for (int d = Dim - 1; d >= 0; --d) {
                                  linear = linear * cells_per_axis_[d] + axis_cell(d, x[d][i]);
                              }
                              keys_[i] = rank_of_linear_[linear];
                          }
                      });
    order_.resize(n);
    sort_.sort(keys_, static_cast<std::uint32_t>(cell_count_), order_, cell_start_);
}

template <int Dim>
void CellGrid<Dim>::record_build_positions(const Positions& x, std::size_t n) {
    for (int d = 0; d < Dim; ++d) {
        build_position_[d].resize(n);
        const Real* from = x[d];
        Real* x0 = build_position_[d].data();
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, particle_grain),
                          [=](const tbb::blocked_range<std::size_t>& r) {
                              std::copy(from + r.begin(), from + r.end(), x0 + r.begin());
                          });
    }
    built_size_ = n;
}

template <int Dim>
bool CellGrid<Dim>::moved_since_build(const Positions& x, std::size_t n) const {
    if (n != built_size_) {
        return true;
    }
    // Has any particle moved at least skin / 2 (or to a non-finite position)? A logical
    // or, like a max, does not depend on how TBB splits the range.
    const Real half_skin = skin_ / 2;
    const Real limit = half_skin * half_skin;
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, particle_grain), false,
        [&](const tbb::blocked_range<std::size_t>& r, bool moved) {
            if (moved) {
                return true;
            }
            int far = 0; // branch-free, so the loop vectorises
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                Real s = 0;
                for (int d = 0; d < Dim; ++d) {
                    const Real dx = x[d][i] - build_position_[d][i];
                    s += dx * dx;
                }
                far |= !(s < limit);
            }
            return far != 0;
        },
        [](bool a, bool b) { return a || b; });
}

template <int Dim>
CellIndex CellGrid<Dim>::cell_of(ParticleIndex a) const {
    const auto after = std::upper_bound(cell_start_.begin(), cell_start_.end(), a);
    return static_cast<CellIndex>(after - cell_start_.begin() - 1);
}

template <int Dim>
NeighbourRanges<Dim> CellGrid<Dim>::neighbour_ranges(std::size_t cell) const {
    NeighbourRanges<Dim> ranges;
    for_each_neighbour_range(cell, [&ranges](ParticleIndex begin, ParticleIndex end, const Point&) {
        ranges.push_back({begin, end});
    });
    return ranges;
}

template class CellGrid<2>;
template class CellGrid<3>;

} // namespace ecc
