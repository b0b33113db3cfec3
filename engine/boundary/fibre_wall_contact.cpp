#include "boundary/fibre_wall_contact.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "boundary/dummy_sampling.hpp"

namespace ecc {

namespace {

// Calls f(k, behind) for each acting first-layer dummy k within the support whose patch
// holds the point x, with behind = depth_k - (x - x_k) . n_k (how far x is behind k's
// face; x - x_k through the periodic shift). x is read afresh for every dummy, so f may
// move it.
template <int D, class F>
void for_each_patch_holding(const std::array<Real, D>& x, const BoundaryParticles& walls,
                            const CellGrid<D>& wall_grid, Real spacing, F&& f) {
    const Real support2 = wall_grid.support() * wall_grid.support();
    wall_grid.for_each_neighbour_range(
        wall_grid.cell_containing(x),
        [&](ParticleIndex begin, ParticleIndex end, const std::array<Real, D>& shift) {
            for (ParticleIndex k = begin; k != end; ++k) {
                std::array<Real, D> r;
                Real r2 = 0;
                for (int d = 0; d < D; ++d) {
                    r[d] = x[d] - (walls.x[d][k] + shift[d]);
                    r2 += r[d] * r[d];
                }
                if (const auto behind =
                        behind_first_layer_face<D>(walls, k, r, r2, spacing, support2)) {
                    f(k, *behind);
                }
            }
        });
}

} // namespace

template <int D>
std::size_t hold_fibres_off_walls(Particles& p, const BoundaryParticles& walls,
                                  const CellGrid<D>& wall_grid, Real spacing) {
    if (walls.size() == 0) {
        return 0;
    }
    const Real margin = dummy_face_margin(spacing);
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, p.size(), 1024), std::size_t{0},
        [&](const tbb::blocked_range<std::size_t>& range, std::size_t moved) {
            for (std::size_t a = range.begin(); a != range.end(); ++a) {
                if (p.kind[a] != Kind::fibre) {
                    continue;
                }
                std::array<Real, D> x;
                for (int d = 0; d < D; ++d) {
                    x[d] = p.x[d][a];
                }
                bool behind_a_face = false, held = false;
                for_each_patch_holding<D>(
                    x, walls, wall_grid, spacing, [&](ParticleIndex, Real behind) {
                        behind_a_face = behind_a_face || (behind > 0 && behind < margin);
                        held = held || behind <= 0;
                    });
                if (!behind_a_face || held) {
                    continue;
                }
                // Face by face (a corner has two), each from where the previous push left
                // the particle.
                for_each_patch_holding<D>(
                    x, walls, wall_grid, spacing, [&](ParticleIndex k, Real behind) {
                        if (!(behind > 0 && behind < margin)) {
                            return;
                        }
                        Real into_wall = 0;
                        for (int d = 0; d < D; ++d) {
                            x[d] += behind * walls.normal[d][k];
                            into_wall += (p.v[d][a] - walls.v[d][k]) * walls.normal[d][k];
                        }
                        if (into_wall < 0) {
                            for (int d = 0; d < D; ++d) {
                                p.v[d][a] -= into_wall * walls.normal[d][k];
                            }
                        }
                    });
                for (int d = 0; d < D; ++d) {
                    p.x[d][a] = x[d];
                }
                ++moved;
            }
            return moved;
        },
        [](std::size_t x, std::size_t y) { return x + y; });
}

template std::size_t hold_fibres_off_walls<2>(Particles&, const BoundaryParticles&,
                                              const CellGrid<2>&, Real);
template std::size_t hold_fibres_off_walls<3>(Particles&, const BoundaryParticles&,
                                              const CellGrid<3>&, Real);

} // namespace ecc
