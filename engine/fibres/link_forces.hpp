#pragma once
// The fibre link force (model.md section 5), tension only:
//
//     T_ab = EA (r_ab / r0_ab - 1) r_ab_hat   if r_ab >= r0_ab   (pulls a toward b)
//          = 0                                if r_ab <  r0_ab   (bent or coiled: no push)
//
// with EA = E_f pi d_f^2 / 4, and the fibre-link time-step limit of model.md section 6.
#include <array>
#include <optional>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"
#include "fibres/fibre_parameters.hpp"
#include "particles/particles.hpp"
#include "time/time_step.hpp"

namespace ecc {

// |T_ab| [N] of a link of length r and rest length r0 (0 when compressed).
inline Real link_tension(Real length, Real rest_length, Real axial_stiffness) {
    return length >= rest_length ? axial_stiffness * (length / rest_length - 1) : Real{0};
}

// Adds T_ab / m_a to dv[a] and -T_ab / m_b to dv[b] for every link (a, b) of p.links
// [m/s^2]. One serial pass in link order: each particle's sum is formed in the same order
// whatever the thread count and whatever reordering the particles had (Particles::reorder
// keeps the link order), so the result is bit for bit reproducible. On an axis with a
// period (periods[d] > 0) a link spans the nearest image (a fibre across a periodic
// boundary).
template <int D>
void add_link_accelerations(const Particles& p, Real axial_stiffness,
                            std::array<AlignedVector<Real>*, D> dv,
                            const std::array<Real, D>& periods = {});

// The fibre-link limit C sqrt(m r0_f / EA) for the particles' links: m the smallest mass
// of a linked particle, r0_f the smallest rest length, EA and C from the parameters.
// Absent when there are no links.
std::optional<FibreLinkTimeStep> fibre_link_time_step(const Particles& p,
                                                      const FibreParameters& parameters);

} // namespace ecc
