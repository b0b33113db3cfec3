#pragma once
// The implicit viscous step's coefficients at one evaluation (solver/viscous_system.hpp),
// those that do not depend on the interval tau of the solve: pass 2 (force_pass with
// ViscousTerm::implicit) writes them as it walks the same pairs and boundary neighbours,
// at the evaluation's positions, densities and masses, with mu_eff frozen from pass 1.
//
//   pair[j]          m_a m_b g_ab at the fluid list's entry j of b in a's row: 0 beyond
//                    the support (the list reaches support + skin) and at a's own position
//   pair_sum[a]      sum_b m_a m_b g_ab
//   friction[a]      m_a |c_a| = m_a sum_k |c_ak|, the wall friction's factor
//   friction_pull[d] m_a sum_k |c_ak| v_k,d
#include <array>
#include <cstddef>

#include "core/aligned_vector.hpp"
#include "neighbours/neighbour_list.hpp"

namespace ecc {

template <int D>
struct ViscousCoefficients {
    const NeighbourList<D>* neighbours = nullptr; // the list `pair` follows
    AlignedVector<Real> pair;
    AlignedVector<Real> pair_sum;
    AlignedVector<Real> friction;
    std::array<AlignedVector<Real>, D> friction_pull;

    // Sized for `list` and n particles, before pass 2 writes them.
    void prepare(const NeighbourList<D>& list, std::size_t n) {
        neighbours = &list;
        pair.resize(list.entry_count());
        pair_sum.resize(n);
        friction.resize(n);
        for (int d = 0; d < D; ++d) {
            friction_pull[d].resize(n);
        }
    }
};

} // namespace ecc
