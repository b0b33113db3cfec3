#pragma once
// The fibre links' tension (model.md section 5) integrated by linearised backward Euler,
// `fibre_link_solver = implicit`: section 6 integrates it explicitly, and the explicit
// midpoint rule gains energy on a stretched link at any dt (+(omega dt)^4 / 4 a step) and
// needs the fibre-link time-step limit. Over an interval tau, at the positions x_e of the
// evaluation, with every other rate already in the velocities v:
//
//   m_a v'_a = m_a v_a + tau F_a(x_e + tau v'),   F(x_e + dx) ~ F(x_e) - L dx,
//
// where L is the links' stiffness: for a stretched link (a, b) of length r >= r0 and
// direction u = (x_b - x_a) / r, the Jacobian of T_ab with respect to x_b,
//
//   K = EA / r0 [ u u^T + (1 - r0 / r) (I - u u^T) ]   (positive semi-definite),
//
// enters L as +K on the diagonal blocks of a and b and -K between them; a slack link adds
// nothing (no force, no stiffness). With v' = v + dv:
//
//   (M + tau^2 L) dv = tau F(x_e) - tau^2 L v,
//
// symmetric positive definite and block tridiagonal along each chain: solved exactly, one
// fibre at a time (block Thomas algorithm, each pivot block by its Cholesky factor: a
// light fibre particle's mass is ~3e-7 of tau^2 EA / r0 at the implicit pressure's dt, and
// the 3x3 cofactor inverse lost a sub-chain's rigid motion to rounding, giving it 11.5 m/s
// in the U-box). The link modes are then stable and damped at
// any dt (for one stretched link the step's amplification stays below 1 for every
// omega dt), so the fibre-link limit of section 6 is dropped. Linear momentum is
// conserved exactly: the link forces and L's block columns sum to zero over a chain.
#include <array>

#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

// Replaces the velocities of the linked particles of `p` by v' above, for the interval
// `tau` at the current positions. Links must come in chains as fibre generation adds
// them (link k + 1 starts where link k ends, within a fibre). On an axis with a period
// (periods[d] > 0) a link spans the nearest image. One fibre per task: each writes only its
// own particles, so the result does not depend on the number of threads.
template <int D>
void apply_implicit_link_step(Particles& p, Real axial_stiffness,
                              const std::array<Real, D>& periods, Real tau);

} // namespace ecc
