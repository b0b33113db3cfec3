#include "solver/stability_check.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "boundary/dummy_sampling.hpp"
#include "boundary/wall_force.hpp"

namespace ecc {

namespace {

enum class Problem { none, not_finite, density, outside_domain, crossed_wall };

// Whether r = x_a - x_k is behind boundary particle k (psi = r.n_k < 0) and within its
// footprint, where the wall force's tangential factor P(xi) is nonzero.
template <int D>
bool behind_within_footprint(const BoundaryParticles& walls, ParticleIndex k,
                             const std::array<Real, D>& r) {
    const WallPoint<D, Real> point = wall_point<D>(walls, k);
    Real psi = 0;
    for (int d = 0; d < D; ++d) {
        psi += r[d] * point.normal[d];
    }
    return psi < 0 && tangential_factor<D>(r, psi, point) > 0;
}

template <int D>
Problem problem_of(const Particles& p, std::size_t a, const StabilityLimits& limits,
                   const std::array<Real, D>& lower, const std::array<Real, D>& upper,
                   const BoundaryParticles& walls, const CellGrid<D>& wall_grid) {
    bool finite = std::isfinite(p.rho[a]);
    for (int d = 0; d < D; ++d) {
        finite = finite && std::isfinite(p.x[d][a]) && std::isfinite(p.v[d][a]);
    }
    if (!finite) {
        return Problem::not_finite;
    }
    const Real ratio = p.rho[a] / limits.rho0;
    if (ratio < limits.min_density_ratio || ratio > limits.max_density_ratio) {
        return Problem::density;
    }
    typename CellGrid<D>::Point position;
    for (int d = 0; d < D; ++d) {
        position[d] = p.x[d][a];
        // A periodic axis has no outside: the solver wraps positions into the period.
        if (!wall_grid.periodic()[d] && (position[d] < lower[d] || position[d] > upper[d])) {
            return Problem::outside_domain;
        }
    }
    if (walls.size() == 0) {
        return Problem::none;
    }
    // Repulsive walls: the nearest acting boundary particle within the support decides.
    // Dummy walls: a first-layer dummy whose face the particle is behind, by more than the
    // face margin dx / 2 and by less than dx, and none whose face holds it.
    const Real support2 = wall_grid.support() * wall_grid.support();
    const Real margin = dummy_face_margin(limits.spacing);
    const Real first_layer2 = 1.5 * limits.spacing * limits.spacing;
    Real nearest = support2;
    bool behind_nearest = false, behind_a_dummy_face = false, held_by_a_dummy_face = false;
    wall_grid.for_each_neighbour_range(
        wall_grid.cell_containing(position),
        [&](ParticleIndex begin, ParticleIndex end, const std::array<Real, D>& shift) {
            for (ParticleIndex k = begin; k != end; ++k) {
                if (walls.acting[k] == 0) {
                    continue;
                }
                std::array<Real, D> r;
                Real r2 = 0;
                for (int d = 0; d < D; ++d) {
                    r[d] = position[d] - (walls.x[d][k] + shift[d]);
                    r2 += r[d] * r[d];
                }
                if (walls.depth[k] > 0) {
                    if (const auto face =
                            behind_first_layer_face<D>(walls, k, r, r2, limits.spacing, support2)) {
                        const Real behind = *face;
                        behind_a_dummy_face =
                            behind_a_dummy_face ||
                            (r2 < first_layer2 && behind > margin && behind < 2 * margin);
                        held_by_a_dummy_face = held_by_a_dummy_face || behind <= margin;
                    }
                } else if (r2 < nearest) {
                    nearest = r2;
                    behind_nearest = behind_within_footprint<D>(walls, k, r);
                }
            }
        });
    const bool past_the_dummies = behind_a_dummy_face && !held_by_a_dummy_face;
    return behind_nearest || past_the_dummies ? Problem::crossed_wall : Problem::none;
}

} // namespace

template <int D>
std::optional<Instability>
check_stability(const Particles& p, const StabilityLimits& limits, const std::array<Real, D>& lower,
                const std::array<Real, D>& upper, const BoundaryParticles& walls,
                const CellGrid<D>& wall_grid) {
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    const std::size_t first = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, p.size(), 1024), none,
        [&](const tbb::blocked_range<std::size_t>& r, std::size_t found) {
            for (std::size_t a = r.begin(); a != r.end() && a < found; ++a) {
                if (problem_of<D>(p, a, limits, lower, upper, walls, wall_grid) != Problem::none) {
                    return a;
                }
            }
            return found;
        },
        [](std::size_t x, std::size_t y) { return x < y ? x : y; });
    if (first == none) {
        return std::nullopt;
    }
    const Problem problem = problem_of<D>(p, first, limits, lower, upper, walls, wall_grid);
    std::string position = "(";
    for (int d = 0; d < D; ++d) {
        position += fmt::format("{}{:.6g}", d ? ", " : "", p.x[d][first]);
    }
    position += ") m";
    const char* reason = problem == Problem::not_finite       ? "non-finite state"
                         : problem == Problem::density        ? "density out of range"
                         : problem == Problem::outside_domain ? "particle left the domain"
                                                              : "particle crossed a wall";
    return Instability{reason,
                       fmt::format("{} particle {} (id {}) at {}, density {:.6g} kg/m^3",
                                   to_string(p.kind[first]), first, p.id[first], position,
                                   p.rho[first]),
                       static_cast<ParticleIndex>(first)};
}

template std::optional<Instability>
check_stability<2>(const Particles&, const StabilityLimits&, const std::array<Real, 2>&,
                   const std::array<Real, 2>&, const BoundaryParticles&, const CellGrid<2>&);
template std::optional<Instability>
check_stability<3>(const Particles&, const StabilityLimits&, const std::array<Real, 3>&,
                   const std::array<Real, 3>&, const BoundaryParticles&, const CellGrid<3>&);

} // namespace ecc
