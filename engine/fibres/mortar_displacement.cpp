#include "fibres/mortar_displacement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ecc {

namespace {

// The mortar particles binned in cells of edge `spacing` over their bounding box, each
// cell's particles in index order (a compressed row per cell).
template <int D>
class MortarCells {
public:
    MortarCells(const Particles& particles, ParticleIndex end, Real spacing)
        : particles_(particles), edge_(spacing) {
        lower_.fill(std::numeric_limits<Real>::max());
        std::array<Real, D> upper;
        upper.fill(std::numeric_limits<Real>::lowest());
        for (ParticleIndex a = 0; a < end; ++a) {
            if (particles.kind[a] == Kind::mortar) {
                for (int d = 0; d < D; ++d) {
                    lower_[d] = std::min(lower_[d], particles.x[d][a]);
                    upper[d] = std::max(upper[d], particles.x[d][a]);
                }
            }
        }
        std::size_t cells = 1;
        for (int d = 0; d < D; ++d) {
            size_[d] = std::max<std::int64_t>(
                1, static_cast<std::int64_t>(std::floor((upper[d] - lower_[d]) / edge_)) + 1);
            cells *= static_cast<std::size_t>(size_[d]);
        }
        start_.assign(cells + 1, 0);
        for (ParticleIndex a = 0; a < end; ++a) {
            if (particles.kind[a] == Kind::mortar) {
                ++start_[linear(cell_of(a)) + 1];
            }
        }
        for (std::size_t c = 0; c < cells; ++c) {
            start_[c + 1] += start_[c];
        }
        members_.resize(start_[cells]);
        std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
        for (ParticleIndex a = 0; a < end; ++a) { // ascending: each cell's row in index order
            if (particles.kind[a] == Kind::mortar) {
                members_[next[linear(cell_of(a))]++] = a;
            }
        }
    }

    // The nearest mortar particle to fibre particle f not yet removed (the lower index on a
    // tie), or `none`. Rings of cells around f's cell are searched outwards until no
    // unsearched cell can hold a nearer one: a cell of ring r + 1 lies at least r edges
    // away (also for a point beyond the box: its cell is clamped into it, on that side).
    ParticleIndex nearest(ParticleIndex f, const std::vector<std::uint8_t>& removed) const {
        const std::array<std::int64_t, D> centre = cell_of(f);
        const std::int64_t widest = *std::max_element(size_.begin(), size_.end());
        ParticleIndex best = none;
        Real best_distance2 = std::numeric_limits<Real>::max();
        for (std::int64_t ring = 0; ring <= widest; ++ring) {
            visit_ring(centre, ring, [&](std::size_t cell) {
                for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) {
                    const ParticleIndex a = members_[k];
                    const Real r2 = distance2(a, f);
                    if (!removed[a] &&
                        (r2 < best_distance2 || (r2 == best_distance2 && a < best))) {
                        best = a;
                        best_distance2 = r2;
                    }
                }
            });
            const Real reach = static_cast<Real>(ring) * edge_;
            if (best != none && best_distance2 <= reach * reach) {
                break;
            }
        }
        return best;
    }

    static constexpr ParticleIndex none = std::numeric_limits<ParticleIndex>::max();

private:
    std::array<std::int64_t, D> cell_of(ParticleIndex a) const {
        std::array<std::int64_t, D> cell;
        for (int d = 0; d < D; ++d) {
            const auto c =
                static_cast<std::int64_t>(std::floor((particles_.x[d][a] - lower_[d]) / edge_));
            cell[d] = std::clamp<std::int64_t>(c, 0, size_[d] - 1);
        }
        return cell;
    }

    std::size_t linear(const std::array<std::int64_t, D>& cell) const {
        std::size_t index = 0;
        for (int d = D - 1; d >= 0; --d) {
            index = index * static_cast<std::size_t>(size_[d]) + static_cast<std::size_t>(cell[d]);
        }
        return index;
    }

    Real distance2(ParticleIndex a, ParticleIndex b) const {
        Real r2 = 0;
        for (int d = 0; d < D; ++d) {
            const Real e = particles_.x[d][a] - particles_.x[d][b];
            r2 += e * e;
        }
        return r2;
    }

    // Calls f(cell) for each cell in the box whose largest offset from `centre` is `ring`.
    template <class F>
    void visit_ring(const std::array<std::int64_t, D>& centre, std::int64_t ring, F&& f) const {
        std::array<std::int64_t, D> low, high, cell;
        for (int d = 0; d < D; ++d) {
            low[d] = std::max<std::int64_t>(0, centre[d] - ring);
            high[d] = std::min<std::int64_t>(size_[d] - 1, centre[d] + ring);
            if (low[d] > high[d]) {
                return;
            }
        }
        cell = low;
        while (true) {
            std::int64_t offset = 0;
            for (int d = 0; d < D; ++d) {
                offset = std::max(offset, std::abs(cell[d] - centre[d]));
            }
            if (offset == ring) {
                f(linear(cell));
            }
            int d = 0;
            while (d < D && ++cell[d] > high[d]) {
                cell[d] = low[d];
                ++d;
            }
            if (d == D) {
                return;
            }
        }
    }

    const Particles& particles_;
    Real edge_;
    std::array<Real, D> lower_;
    std::array<std::int64_t, D> size_;
    std::vector<std::size_t> start_;
    std::vector<ParticleIndex> members_;
};

} // namespace

template <int D>
std::size_t displace_nearest_mortar(Particles& particles, ParticleIndex first_fibre_particle,
                                    Real spacing) {
    if (!(spacing > 0) || first_fibre_particle > particles.size()) {
        throw std::invalid_argument("displace_nearest_mortar: spacing <= 0 or a bad first index");
    }
    if (first_fibre_particle == 0) {
        return 0; // no mortar to displace (a scene check refuses an empty fill earlier)
    }
    const MortarCells<D> cells(particles, first_fibre_particle, spacing);
    std::vector<std::uint8_t> removed(particles.size(), 0);
    std::size_t count = 0;
    for (auto f = first_fibre_particle; f < particles.size(); ++f) {
        const ParticleIndex a = cells.nearest(f, removed);
        if (a == MortarCells<D>::none) {
            break;
        }
        removed[a] = 1;
        ++count;
    }
    particles.erase(removed);
    return count;
}

template std::size_t displace_nearest_mortar<2>(Particles&, ParticleIndex, Real);
template std::size_t displace_nearest_mortar<3>(Particles&, ParticleIndex, Real);

} // namespace ecc
