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
// The coefficients that do not depend on tau (m_a m_b g_ab per pair, the friction sums)
// come from pass 2 of the evaluation (solver/viscous_coefficients.hpp: mu_eff frozen from
// pass 1, positions and densities of the evaluation), in rows that follow the fluid's
// neighbour list entry for entry. Assembling for an interval only sets the diagonal and
// the wall part of the right-hand side; a product with the matrix streams the list and
// the weights, taking w_ab = tau m_a m_b g_ab as tau times the row's sum. Every row is
// written by its own particle (gather form): nothing depends on the number of threads.
#include <array>
#include <cstddef>
#include <cstring>

#include "core/aligned_vector.hpp"
#include "core/simd.hpp"
#include "solver/viscous_coefficients.hpp"

namespace ecc {

template <int D>
class ViscousSystem {
public:
    // The matrix for the interval `tau` from pass 2's coefficients and the particles'
    // masses. It refers to `coefficients` (and their neighbour list): valid until the next
    // evaluation writes them.
    void assemble(const ViscousCoefficients<D>& coefficients, const AlignedVector<Real>& mass,
                  Real tau) {
        coefficients_ = &coefficients;
        tau_ = tau;
        const std::size_t n = mass.size();
        diagonal_.resize(n);
        inverse_diagonal_.resize(n);
        for (int d = 0; d < D; ++d) {
            wall_rhs_[d].resize(n);
        }
        for (std::size_t a = 0; a < n; ++a) {
            diagonal_[a] = mass[a] + tau * (coefficients.pair_sum[a] + coefficients.friction[a]);
            inverse_diagonal_[a] = 1 / diagonal_[a];
            for (int d = 0; d < D; ++d) {
                wall_rhs_[d][a] = tau * coefficients.friction_pull[d][a];
            }
        }
    }

    std::size_t size() const { return diagonal_.size(); }
    // Components per particle in the interleaved vectors: D, padded to 4 in 3D, so that a
    // neighbour's components are one vector load (Components below).
    static constexpr int stride = D == 3 ? 4 : D;
    // y_d = (A x_d)_a, x interleaved (x_d of particle b at x[stride b + d], the padding 0).
    void row(std::size_t a, const Real* x, std::array<Real, D>& y) const {
        // A neighbour's stride components as one vector: one load and one multiply-add an
        // entry (memcpy: read from the array of Real without breaking its aliasing rules;
        // it compiles to the one load). Vectors go by reference only: passed or returned by
        // value they would change the calling convention between SSE and AVX builds.
        using Components = simd::RealVector<stride>;
        const auto add = [x](Components& sum, Real w, ParticleIndex b) {
            Components xb;
            std::memcpy(&xb, x + stride * std::size_t{b}, sizeof xb);
            sum += w * xb;
        };
        const NeighbourList<D>& neighbours = *coefficients_->neighbours;
        const ParticleIndex* index = neighbours.indices();
        const Real* weight = coefficients_->pair.data();
        std::size_t j = neighbours.start(static_cast<ParticleIndex>(a));
        const std::size_t end = neighbours.start(static_cast<ParticleIndex>(a + 1));
        // Four independent partial sums, so that consecutive entries do not wait on one
        // another's multiply-add.
        Components off[4] = {};
        for (; j + 4 <= end; j += 4) {
            for (int u = 0; u < 4; ++u) {
                add(off[u], weight[j + u], index[j + u]);
            }
        }
        for (int u = 0; j != end; ++j, ++u) {
            add(off[u], weight[j], index[j]);
        }
        const Components sum = (off[0] + off[1]) + (off[2] + off[3]);
        for (int d = 0; d < D; ++d) {
            y[d] = diagonal_[a] * x[stride * a + d] - tau_ * sum[d];
        }
    }
    Real inverse_diagonal(std::size_t a) const { return inverse_diagonal_[a]; }
    Real diagonal(std::size_t a) const { return diagonal_[a]; }
    // tau m_a sum_k |c_ak| v_k,d: the wall friction's part of the right-hand side.
    const AlignedVector<Real>& wall_rhs(int d) const { return wall_rhs_[d]; }
    // Off-diagonal entries (the neighbour list's, those beyond the support with weight 0).
    std::size_t entries() const { return coefficients_->pair.size(); }

private:
    const ViscousCoefficients<D>* coefficients_ = nullptr;
    Real tau_ = 0;
    AlignedVector<Real> diagonal_;
    AlignedVector<Real> inverse_diagonal_;
    std::array<AlignedVector<Real>, D> wall_rhs_;
};

} // namespace ecc
