#pragma once
// What pass 2 (solver/force_pass.hpp) reads of a neighbour b besides its position,
// velocity, density and mass (pair_loop::PackedNeighbours): P_b/rho_b^2, the viscous
// stress tau_b/rho_b^2 (components in stress_index's order) and mu_eff,b, in one
// cache line per particle. Pass 1 (solver/gradient_pass.hpp) writes a particle's row when
// it has its stress; pass 2 reads a batch of eight neighbours' rows with eight loads and a
// register transpose (simd::load_transposed) instead of a gather for each column. The
// rows are rewritten every evaluation, so they are not particle fields (a re-sort does
// not move them).
#include <array>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "core/simd.hpp"
#include "sph/pair_loop.hpp"

namespace ecc {

// Index of tau_ij among the stress_components of the symmetric stress (i <= j or i > j
// alike): xx, xy, [xz,] yy, [yz, zz].
template <int D>
constexpr int stress_index(int i, int j) {
    if (i > j) {
        const int t = i;
        i = j;
        j = t;
    }
    // Row-major upper triangle: (0,0) (0,1) [(0,2)] (1,1) [(1,2) (2,2)].
    return i * D - i * (i - 1) / 2 + (j - i);
}

template <int D>
class PackedForceTerms {
public:
    static constexpr int width = 8;
    static constexpr int stress_components = D * (D + 1) / 2;
    static constexpr int pressure_column = 0;
    static constexpr int stress_column = 1;
    static constexpr int viscosity_column = stress_column + stress_components;
    static_assert(viscosity_column < width);

    void resize(std::size_t particles) { rows_.resize(width * particles); }

    // Particle a's row: P_a/rho_a^2, tau_a/rho_a^2 and mu_eff,a (the padding set to 0).
    void write(ParticleIndex a, Real pressure_term, const std::array<Real, stress_components>& tau,
               Real mu_eff) {
        Real* row = rows_.data() + width * std::size_t{a};
        row[pressure_column] = pressure_term;
        for (int k = 0; k < stress_components; ++k) {
            row[stress_column + k] = tau[k];
        }
        row[viscosity_column] = mu_eff;
        for (int k = viscosity_column + 1; k < width; ++k) {
            row[k] = 0;
        }
    }

    const Real* row(ParticleIndex a) const { return rows_.data() + width * std::size_t{a}; }
    const Real* rows() const { return rows_.data(); }

    // tau_ij,a / rho_a^2 (k = stress_index).
    Real stress_over_rho2(ParticleIndex a, int k) const { return row(a)[stress_column + k]; }

private:
    AlignedVector<Real> rows_;
};

// A neighbour's row, for a scalar or a batch of neighbours.
template <int D, class T>
struct ForceTerms {
    T pressure_term;                                                   // P/rho^2
    std::array<T, PackedForceTerms<D>::stress_components> stress_term; // tau/rho^2
    T mu_eff;

    [[gnu::always_inline]] static ForceTerms from_columns(const T* column) {
        ForceTerms out;
        out.pressure_term = column[PackedForceTerms<D>::pressure_column];
        for (int k = 0; k < PackedForceTerms<D>::stress_components; ++k) {
            out.stress_term[k] = column[PackedForceTerms<D>::stress_column + k];
        }
        out.mu_eff = column[PackedForceTerms<D>::viscosity_column];
        return out;
    }
};

// b a particle index (T = Real) or a pair_loop::Gathered batch (T = pair_loop::Batch).
template <class T, int D, class Neighbour>
[[gnu::always_inline]] inline ForceTerms<D, T> load_force_terms(const PackedForceTerms<D>& terms,
                                                                const Neighbour& b) {
    return pair_loop::load_row<ForceTerms<D, T>>(terms, b);
}

} // namespace ecc
