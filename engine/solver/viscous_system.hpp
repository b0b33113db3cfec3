#pragma once
// The linear system of one backward-Euler viscous solve (model.md sections 3, 4 and 6):
// over an interval tau, with the pair-form viscous term (solver/pair_viscosity.hpp) and the
// wall friction (boundary/wall_force.hpp) taken at the new velocity v and everything else
// in the right-hand side s,
//
//   v_a = s_a + tau [ sum_b m_b g_ab (v_b - v_a) + sum_k c_ak (v_a - v_k) ],
//
// with c_ak <= 0 the friction factor of boundary particle k (its velocity v_k is known).
// Multiplied by m_a, for each velocity component:
//
//   (m_a + sum_b w_ab + tau m_a |c_a|) v_a - sum_b w_ab v_b = m_a s_a + tau m_a sum_k |c_ak| v_k,
//   w_ab = tau m_a m_b g_ab = w_ba >= 0,   |c_a| = sum_k |c_ak|.
//
// The matrix is symmetric, and x.Ax = sum_a (m_a + tau m_a |c_a|) x_a^2
// + 1/2 sum_ab w_ab (x_a - x_b)^2 > 0: positive definite, for conjugate gradient. It is the
// same for every component, so the 3x3 (2x2) block-Jacobi preconditioner is the Jacobi one.
//
// The coefficients are computed once per solve (mu_eff frozen from pass 1, positions and
// densities of the evaluation) into compact rows, CSR-like: for each particle a, its
// neighbours b within the support (b != a) and w_ab, gathered in the pair loop's order, so
// that a product with the matrix streams memory. Building writes only row a per particle
// (gather form): the rows do not depend on the number of threads.
#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "boundary/boundary_particles.hpp"
#include "boundary/wall_force.hpp"
#include "core/aligned_vector.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"
#include "solver/pair_viscosity.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

template <int D>
class ViscousSystem {
public:
    // Builds the matrix and the wall part of the right-hand side for the interval `tau`
    // at the state of `p` (positions, densities, masses; `mu_eff` per particle), the fluid
    // grid, and the boundary particles with their grid and friction model. The grids must
    // be current (the state of the last evaluation).
    template <class Kernel>
    void assemble(const Particles& p, const AlignedVector<Real>& mu_eff, const CellGrid<D>& grid,
                  const NeighbourList<D>& neighbours, const BoundaryParticles& walls,
                  const CellGrid<D>& wall_grid, const Kernel& w, const WallForceModel<D>& friction,
                  Real tau);

    std::size_t size() const { return diagonal_.size(); }
    // y_d = (A x_d)_a.
    void row(std::size_t a, const std::array<const Real*, D>& x, std::array<Real, D>& y) const {
        std::array<Real, D> off{};
        for (std::size_t j = row_start_[a]; j != row_start_[a + 1]; ++j) {
            const ParticleIndex b = neighbour_[j];
            for (int d = 0; d < D; ++d) {
                off[d] += weight_[j] * x[d][b];
            }
        }
        for (int d = 0; d < D; ++d) {
            y[d] = diagonal_[a] * x[d][a] - off[d];
        }
    }
    Real inverse_diagonal(std::size_t a) const { return inverse_diagonal_[a]; }
    Real diagonal(std::size_t a) const { return diagonal_[a]; }
    // tau m_a sum_k |c_ak| v_k,d: the wall friction's part of the right-hand side.
    const AlignedVector<Real>& wall_rhs(int d) const { return wall_rhs_[d]; }
    // Stored off-diagonal entries (pairs within the support, counted from both sides).
    std::size_t entries() const { return neighbour_.size(); }

private:
    std::vector<std::size_t> row_start_;
    AlignedVector<ParticleIndex> neighbour_;
    AlignedVector<Real> weight_;
    AlignedVector<Real> diagonal_;
    AlignedVector<Real> inverse_diagonal_;
    std::array<AlignedVector<Real>, D> wall_rhs_;
};

namespace detail {

// r_ab^2 for the candidates b (a batch, or one) of a at xa, across `shift`, and whether each
// is a stored pair: strictly inside the support and not at a's own position.
template <int D, class T, class Shift, class Neighbour>
T squared_distance(const Particles& p, const std::array<Real, D>& xa, const Shift& shift,
                   const Neighbour& b) {
    using pair_loop::load;
    T r2(0);
    for (int d = 0; d < D; ++d) {
        const T r = T(xa[d] - shift[d]) - load<T>(p.x[d], b);
        r2 = r2 + r * r;
    }
    return r2;
}
template <class T>
auto is_stored_pair(const T& r2, Real support2) {
    return r2 < T(support2) && r2 > T(0);
}

} // namespace detail

template <int D>
template <class Kernel>
void ViscousSystem<D>::assemble(const Particles& p, const AlignedVector<Real>& mu_eff,
                                const CellGrid<D>& grid, const NeighbourList<D>& neighbours,
                                const BoundaryParticles& walls, const CellGrid<D>& wall_grid,
                                const Kernel& w, const WallForceModel<D>& friction, Real tau) {
    using pair_loop::Batch;
    using pair_loop::load;
    const std::size_t n = p.size();
    const Real support2 = w.support_radius() * w.support_radius();
    const Real eta2 = 0.0025 * support2; // 0.01 h^2
    auto position = [&](ParticleIndex a) {
        std::array<Real, D> xa;
        for (int d = 0; d < D; ++d) {
            xa[d] = p.x[d][a];
        }
        return xa;
    };

    // Row lengths (branch-free lane counts), then their offsets.
    row_start_.assign(n + 1, 0);
    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t) {
        const std::array<Real, D> xa = position(a);
        Batch batch_count(Real(0));
        std::size_t count = 0;
        pair_loop::for_each_neighbour(neighbours, a, [&](auto t, const auto& b, const auto& shift) {
            using T = decltype(t);
            const T r2 = detail::squared_distance<D, T>(p, xa, shift, b);
            if constexpr (std::is_same_v<T, Real>) {
                count += detail::is_stored_pair(r2, support2) ? 1 : 0;
            } else {
                batch_count = batch_count + simd::select(detail::is_stored_pair(r2, support2),
                                                         Batch(Real(1)), Batch(Real(0)));
            }
        });
        row_start_[a + 1] = count + static_cast<std::size_t>(pair_loop::total(batch_count));
    });
    for (std::size_t a = 0; a < n; ++a) {
        row_start_[a + 1] += row_start_[a];
    }
    neighbour_.resize(row_start_[n]);
    weight_.resize(row_start_[n]);
    diagonal_.resize(n);
    inverse_diagonal_.resize(n);
    for (int d = 0; d < D; ++d) {
        wall_rhs_[d].resize(n);
    }

    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t cell) {
        const std::array<Real, D> xa = position(a);
        const Real mass_a = p.mass[a], rho_a = p.rho[a], mu_a = mu_eff[a];
        std::size_t j = row_start_[a];
        Real weight_sum = 0;
        // Stores (b, w_ab) at j and advances j only for a stored pair: the lane's write goes
        // to a dummy otherwise (no branch on the lane's outcome).
        ParticleIndex dummy_neighbour;
        Real dummy_weight;
        auto keep = [&](bool stored, ParticleIndex b, Real weight) {
            ParticleIndex* neighbour = stored ? &neighbour_[j] : &dummy_neighbour;
            Real* slot = stored ? &weight_[j] : &dummy_weight;
            *neighbour = b;
            *slot = weight;
            weight_sum += stored ? weight : Real(0);
            j += stored ? 1 : 0;
        };
        pair_loop::for_each_neighbour(neighbours, a, [&](auto t, const auto& b, const auto& shift) {
            using T = decltype(t);
            const T r2 = detail::squared_distance<D, T>(p, xa, shift, b);
            const auto stored = detail::is_stored_pair(r2, support2);
            if constexpr (std::is_same_v<T, Real>) {
                if (!stored) {
                    return;
                }
            } else if (!xsimd::any(stored)) {
                return; // a batch wholly outside the support
            }
            const T factor = w.gradient_factor(xsimd::sqrt(r2));
            const T g = pair_viscous_coupling(T(mu_a), load<T>(mu_eff, b), T(rho_a),
                                              load<T>(p.rho, b), factor, r2, eta2);
            const T weight = T(tau * mass_a) * load<T>(p.mass, b) * g;
            if constexpr (std::is_same_v<T, Real>) {
                keep(true, b, weight);
            } else {
                alignas(64) Real r2_lanes[simd::lanes], weight_lanes[simd::lanes];
                r2.store_aligned(r2_lanes);
                weight.store_aligned(weight_lanes);
                for (std::size_t l = 0; l < simd::lanes; ++l) {
                    keep(detail::is_stored_pair(r2_lanes[l], support2), b[l], weight_lanes[l]);
                }
            }
        });

        // The wall friction of the boundary particles in the same cells (force_pass's walk).
        WallForceTarget<D> target;
        target.volume = mass_a / rho_a;
        Batch batch_drag(Real(0));
        std::array<Batch, D> batch_pull;
        batch_pull.fill(Batch(Real(0)));
        Real scalar_drag = 0;
        std::array<Real, D> scalar_pull{};
        wall_grid.for_each_neighbour_range(
            cell, [&](ParticleIndex begin, ParticleIndex end, const std::array<Real, D>& shift) {
                for (int d = 0; d < D; ++d) {
                    target.position[d] = xa[d] - shift[d];
                }
                ParticleIndex k = begin;
                for (; k + simd::lanes <= end; k += simd::lanes) {
                    const auto wall = load_wall_point<D, Batch>(walls, k);
                    const Batch drag = wall.acting * friction.friction(w, target, wall); // <= 0
                    batch_drag = batch_drag + drag;
                    for (int d = 0; d < D; ++d) {
                        batch_pull[d] = batch_pull[d] + drag * wall.velocity[d];
                    }
                }
                for (; k != end; ++k) {
                    const auto wall = load_wall_point<D, Real>(walls, k);
                    const Real drag = wall.acting * friction.friction(w, target, wall);
                    scalar_drag += drag;
                    for (int d = 0; d < D; ++d) {
                        scalar_pull[d] += drag * wall.velocity[d];
                    }
                }
            });
        const Real wall_scale = -tau * mass_a; // |c| = -c
        diagonal_[a] =
            mass_a + weight_sum + wall_scale * (pair_loop::total(batch_drag) + scalar_drag);
        inverse_diagonal_[a] = 1 / diagonal_[a];
        for (int d = 0; d < D; ++d) {
            wall_rhs_[d][a] = wall_scale * (pair_loop::total(batch_pull[d]) + scalar_pull[d]);
        }
    });
}

} // namespace ecc
