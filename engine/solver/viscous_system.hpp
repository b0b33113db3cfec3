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
// densities of the evaluation) into rows that follow the fluid's neighbour list entry for
// entry: w_ab at the list's entry of b in a's row, 0 for an entry beyond the support (the
// list reaches support + skin) or at a's own position. No counting pass, no copy of the
// indices, and a product with the matrix streams the list and the weights in batches.
// Building writes only row a per particle (gather form): the rows do not depend on the
// number of threads.
#include <algorithm>
#include <array>

#include "boundary/packed_walls.hpp"
#include "boundary/wall_force.hpp"
#include "core/aligned_vector.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "solver/pair_viscosity.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

template <int D>
class ViscousSystem {
public:
    // Builds the matrix and the wall part of the right-hand side for the interval `tau`
    // at the state of the last evaluation: the fluid particles' packed rows (positions,
    // densities, masses) and `mu_eff`, their grid and neighbour list, their list of
    // boundary neighbours, the boundary particles' packed rows and the friction model. The rows
    // refer to `neighbours`: they are valid until it is rebuilt (assemble again after).
    template <class Kernel>
    void assemble(const pair_loop::PackedNeighbours<D>& packed, const AlignedVector<Real>& mu_eff,
                  const CellGrid<D>& grid, const NeighbourList<D>& neighbours,
                  const NeighbourList<D>& wall_neighbours, const PackedWalls<D>& walls,
                  const Kernel& w, const WallForceModel<D>& friction, Real tau);

    std::size_t size() const { return diagonal_.size(); }
    // Components per particle in the interleaved vectors: D, padded to 4 in 3D, so that a
    // neighbour's components are one aligned vector load (Components below).
    static constexpr int stride = D == 3 ? 4 : D;
    // y_d = (A x_d)_a, x interleaved (x_d of particle b at x[stride b + d], the padding 0,
    // aligned to stride Reals).
    void row(std::size_t a, const Real* x, std::array<Real, D>& y) const {
        // A neighbour's stride components as one vector: one load and one multiply-add an
        // entry.
        using Components = simd::RealVector<stride>;
        const auto* xs = reinterpret_cast<const Components*>(x);
        const ParticleIndex* index = neighbours_->indices();
        const Real* weight = weight_.data();
        std::size_t j = neighbours_->start(static_cast<ParticleIndex>(a));
        const std::size_t end = neighbours_->start(static_cast<ParticleIndex>(a + 1));
        // Four independent partial sums, so that consecutive entries do not wait on one
        // another's multiply-add.
        Components off[4] = {};
        for (; j + 4 <= end; j += 4) {
            for (int u = 0; u < 4; ++u) {
                off[u] += weight[j + u] * xs[index[j + u]];
            }
        }
        for (int u = 0; j != end; ++j, ++u) {
            off[u] += weight[j] * xs[index[j]];
        }
        const Components sum = (off[0] + off[1]) + (off[2] + off[3]);
        for (int d = 0; d < D; ++d) {
            y[d] = diagonal_[a] * x[stride * a + d] - sum[d];
        }
    }
    Real inverse_diagonal(std::size_t a) const { return inverse_diagonal_[a]; }
    Real diagonal(std::size_t a) const { return diagonal_[a]; }
    // tau m_a sum_k |c_ak| v_k,d: the wall friction's part of the right-hand side.
    const AlignedVector<Real>& wall_rhs(int d) const { return wall_rhs_[d]; }
    // Off-diagonal entries (the neighbour list's, those beyond the support with weight 0).
    std::size_t entries() const { return weight_.size(); }

private:
    const NeighbourList<D>* neighbours_ = nullptr; // the list the rows follow
    AlignedVector<Real> weight_;                   // w_ab per list entry
    AlignedVector<Real> diagonal_;
    AlignedVector<Real> inverse_diagonal_;
    std::array<AlignedVector<Real>, D> wall_rhs_;
};

template <int D>
template <class Kernel>
void ViscousSystem<D>::assemble(const pair_loop::PackedNeighbours<D>& packed,
                                const AlignedVector<Real>& mu_eff, const CellGrid<D>& grid,
                                const NeighbourList<D>& neighbours,
                                const NeighbourList<D>& wall_neighbours,
                                const PackedWalls<D>& walls, const Kernel& w,
                                const WallForceModel<D>& friction, Real tau) {
    using pair_loop::Batch;
    using pair_loop::load;
    using pair_loop::load_fields;
    const std::size_t n = mu_eff.size();
    const Real support2 = w.support_radius() * w.support_radius();
    const Real eta2 = 0.0025 * support2; // 0.01 h^2
    neighbours_ = &neighbours;
    weight_.resize(neighbours.entry_count());
    diagonal_.resize(n);
    inverse_diagonal_.resize(n);
    for (int d = 0; d < D; ++d) {
        wall_rhs_[d].resize(n);
    }

    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t) {
        const auto own = load_fields<Real>(packed, a);
        const std::array<Real, D>& xa = own.x;
        const Real mass_a = own.mass, rho_a = own.rho, mu_a = mu_eff[a];
        // for_each_neighbour runs over a's entries in order: j is the entry of b.
        std::size_t j = neighbours.start(a);
        const std::size_t end = neighbours.start(a + 1);
        Batch batch_weight_sum(Real(0));
        pair_loop::for_each_neighbour(
            neighbours, a, [&](const pair_loop::Gathered& b, const auto& shift) {
                using T = pair_loop::Batch;
                const auto other = load_fields<T>(packed, b);
                T r2(0);
                for (int d = 0; d < D; ++d) {
                    const T r = T(xa[d] - shift[d]) - other.x[d];
                    r2 = r2 + r * r;
                }
                const auto stored = r2 < T(support2) && r2 > T(0);
                const T factor = w.gradient_factor(xsimd::sqrt(r2));
                const T g = pair_viscous_coupling(T(mu_a), load<T>(mu_eff, b), T(rho_a), other.rho,
                                                  factor, r2, eta2);
                const T weight = simd::select(stored, T(tau * mass_a) * other.mass * g, T(0));
                // The list's last batch is padded (pair_loop::for_each_neighbour): only its
                // entries of a are stored.
                const std::size_t entries = std::min(simd::lanes, end - j);
                if (entries == simd::lanes) {
                    weight.store_unaligned(weight_.data() + j);
                } else {
                    for (std::size_t l = 0; l < entries; ++l) {
                        weight_[j + l] = weight.get(l);
                    }
                }
                batch_weight_sum = batch_weight_sum + weight;
                j += entries;
            });
        const Real weight_sum = pair_loop::total(batch_weight_sum);

        // The wall friction of a's boundary neighbours (force_pass's wall list).
        WallForceTarget<D> target;
        target.position = xa;
        target.volume = mass_a / rho_a;
        Batch batch_drag(Real(0));
        std::array<Batch, D> batch_pull;
        batch_pull.fill(Batch(Real(0)));
        pair_loop::for_each_neighbour(
            wall_neighbours, a, [&](const pair_loop::Gathered& k, const auto& shift) {
                using T = pair_loop::Batch;
                const auto wall = wall_image<D, T>(walls, k, shift);
                const T drag = wall.acting * friction.friction(w, target, wall); // <= 0
                batch_drag = batch_drag + drag;
                for (int d = 0; d < D; ++d) {
                    batch_pull[d] = batch_pull[d] + drag * wall.velocity[d];
                }
            });
        const Real wall_scale = -tau * mass_a; // |c| = -c
        diagonal_[a] = mass_a + weight_sum + wall_scale * pair_loop::total(batch_drag);
        inverse_diagonal_[a] = 1 / diagonal_[a];
        for (int d = 0; d < D; ++d) {
            wall_rhs_[d][a] = wall_scale * pair_loop::total(batch_pull[d]);
        }
    });
}

} // namespace ecc
