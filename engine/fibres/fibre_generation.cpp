#include "fibres/fibre_generation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/machine_memory.hpp"

namespace ecc {

namespace {

// The points a new fibre particle must keep d_min away from, hashed by their cell of edge
// d_min: every point closer than d_min to x lies in x's cell or one of its 3^D - 1
// neighbours. Cells share buckets when their hashes collide; that only adds candidates,
// each checked by its distance. Insertion keeps the particle arrays untouched (a CellGrid
// build would re-sort them).
template <int D>
class PointHashGrid {
public:
    using Point = std::array<Real, D>;

    PointHashGrid(Real cell_edge, std::size_t expected_points)
        : inverse_edge_(1 / cell_edge),
          head_(std::bit_ceil(std::max<std::size_t>(1024, 2 * expected_points)), none),
          mask_(head_.size() - 1) {
        points_.reserve(expected_points);
        next_.reserve(expected_points);
    }

    void insert(const Point& x) {
        const std::size_t bucket = bucket_of(cell_of(x));
        points_.push_back(x);
        next_.push_back(head_[bucket]);
        head_[bucket] = static_cast<std::uint32_t>(points_.size() - 1);
    }

    bool any_closer_than(const Point& x, Real distance) const {
        const Real limit2 = distance * distance;
        const std::array<std::int64_t, D> centre = cell_of(x);
        constexpr int neighbour_cells = D == 2 ? 9 : 27;
        for (int k = 0; k < neighbour_cells; ++k) {
            std::array<std::int64_t, D> cell = centre;
            for (int d = 0, rest = k; d < D; ++d, rest /= 3) {
                cell[d] += rest % 3 - 1;
            }
            for (std::uint32_t i = head_[bucket_of(cell)]; i != none; i = next_[i]) {
                Real r2 = 0;
                for (int d = 0; d < D; ++d) {
                    const Real dr = points_[i][d] - x[d];
                    r2 += dr * dr;
                }
                if (r2 < limit2) {
                    return true;
                }
            }
        }
        return false;
    }

private:
    static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

    std::array<std::int64_t, D> cell_of(const Point& x) const {
        std::array<std::int64_t, D> cell;
        for (int d = 0; d < D; ++d) {
            cell[d] = static_cast<std::int64_t>(std::floor(x[d] * inverse_edge_));
        }
        return cell;
    }

    std::size_t bucket_of(const std::array<std::int64_t, D>& cell) const {
        static constexpr std::uint64_t multiplier[3] = {
            0x9E3779B97F4A7C15ull, 0xC2B2AE3D27D4EB4Full, 0x165667B19E3779F9ull};
        std::uint64_t h = 0;
        for (int d = 0; d < D; ++d) {
            h += static_cast<std::uint64_t>(cell[d]) * multiplier[d];
        }
        h ^= h >> 29;
        return static_cast<std::size_t>(h) & mask_;
    }

    Real inverse_edge_;
    std::vector<std::uint32_t> head_;
    std::size_t mask_;
    std::vector<Point> points_;
    std::vector<std::uint32_t> next_;
};

template <int D>
std::array<Real, D> position_of(const Particles& p, std::size_t a) {
    std::array<Real, D> x;
    for (int d = 0; d < D; ++d) {
        x[d] = p.x[d][a];
    }
    return x;
}

// A unit direction (model.md section 5): 3D azimuth phi uniform in [0, 2 pi) and inclination
// psi from the horizontal uniform in [0, psi_max]; 2D (cos psi, sin psi), psi uniform in
// [-psi_max, psi_max]. The inclination is drawn first.
template <int D>
std::array<Real, D> draw_direction(std::mt19937_64& random, Real max_inclination) {
    if constexpr (D == 2) {
        const Real psi = max_inclination * (2 * unit_uniform(random) - 1);
        return {std::cos(psi), std::sin(psi)};
    } else {
        const Real psi = max_inclination * unit_uniform(random);
        const Real phi = 2 * std::numbers::pi * unit_uniform(random);
        return {std::cos(psi) * std::cos(phi), std::cos(psi) * std::sin(phi), std::sin(psi)};
    }
}

} // namespace

template <int D>
GeneratedFibres add_fibres(Particles& particles, const FibreParameters& parameters,
                           const FibreFill<D>& fill) {
    using Point = std::array<Real, D>;
    const FibreFillRegion<D>& region = fill.region;
    for (int d = 0; d < D; ++d) {
        if (!(region.upper[d] > region.lower[d])) {
            throw std::invalid_argument("add_fibres: the fill region box is empty");
        }
    }
    if (!(fill.dx > 0) || !fill.density) {
        throw std::invalid_argument("add_fibres: needs dx > 0 and a density function");
    }

    std::size_t mortar = 0;
    std::int32_t largest_fibre_id = no_fibre;
    for (std::size_t a = 0; a < particles.size(); ++a) {
        mortar += particles.kind[a] == Kind::mortar;
        largest_fibre_id = std::max(largest_fibre_id, particles.fibre_id[a]);
    }
    const std::size_t wanted = parameters.fibre_count(mortar);
    const int n = parameters.particles_per_fibre;
    const Real r0 = parameters.rest_length();
    const Real d_min = parameters.min_distance(fill.dx);

    const double needed = static_cast<double>(wanted) * n * bytes_per_particle(D);
    if (needed > physical_memory_bytes()) { // before reserving for them
        throw InputError(fmt::format("fibre_count / fibre_volume_fraction: {} fibres of {} "
                                     "particles would need about {}; this machine has {}",
                                     wanted, n, format_bytes(needed),
                                     format_bytes(physical_memory_bytes())));
    }

    GeneratedFibres result;
    result.first_particle = static_cast<ParticleIndex>(particles.size());
    result.first_fibre_id = largest_fibre_id + 1;
    particles.reserve(particles.size() + wanted * static_cast<std::size_t>(n));

    // d_min = 0 means no distance rule, and no grid.
    std::optional<PointHashGrid<D>> taken;
    if (d_min > 0) {
        taken.emplace(d_min, particles.size() + wanted * static_cast<std::size_t>(n));
        for (std::size_t a = 0; a < particles.size(); ++a) {
            if (particles.kind[a] != Kind::boundary) {
                taken->insert(position_of<D>(particles, a));
            }
        }
    }
    const auto fits = [&](const Point& x) {
        return region.contains(x) && !(taken && taken->any_closer_than(x, d_min));
    };

    std::mt19937_64 random(fill.seed);
    std::vector<Point> chain(static_cast<std::size_t>(n));
    for (std::size_t f = 0; f < wanted; ++f) {
        bool placed = false;
        for (std::int64_t attempt = 0; attempt < parameters.max_tries && !placed; ++attempt) {
            ++result.draws;
            Point centre;
            for (int d = 0; d < D; ++d) {
                centre[d] =
                    region.lower[d] + unit_uniform(random) * (region.upper[d] - region.lower[d]);
            }
            const Point direction = draw_direction<D>(random, parameters.max_inclination);
            for (int k = 0; k < n; ++k) {
                const Real s = (k - 0.5 * (n - 1)) * r0;
                for (int d = 0; d < D; ++d) {
                    chain[k][d] = centre[d] + s * direction[d];
                }
            }
            placed = region.contains(centre) && std::all_of(chain.begin(), chain.end(), fits);
        }
        if (!placed) {
            throw InputError(fmt::format(
                "{}: only {} of {} fibres fit the fill region (fibre_max_tries = {} draws for "
                "the next one, d_min = {} m); lower {} or raise fibre_max_tries",
                parameters.count_key(), f, wanted, parameters.max_tries, d_min,
                parameters.count_key()));
        }
        const auto fibre = static_cast<std::int32_t>(result.first_fibre_id + f);
        for (int k = 0; k < n; ++k) {
            const Real rho = fill.density(chain[k][D - 1]);
            const Real mass = parameters.mass == FibreMass::own_volume
                                  ? fill.reference_density * parameters.fibre_particle_volume(D)
                                  : rho * std::pow(fill.dx, D);
            const ParticleIndex a = particles.add(Kind::fibre, chain[k], rho, mass, fibre);
            if (k > 0) {
                particles.links.add(a - 1, a, r0);
            }
            if (taken) {
                taken->insert(chain[k]);
            }
        }
        ++result.fibres;
    }
    return result;
}

template GeneratedFibres add_fibres<2>(Particles&, const FibreParameters&, const FibreFill<2>&);
template GeneratedFibres add_fibres<3>(Particles&, const FibreParameters&, const FibreFill<3>&);

} // namespace ecc
