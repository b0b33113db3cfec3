#pragma once
// Pass 2 of an evaluation (model.md sections 3 and 4): for every fluid or fibre particle a,
//   d v_a/dt = - sum_b m_b ( P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab + T_ab ) grad_a W~_ab
//              + sum_b m_b ( tau_a/rho_a^2 + tau_b/rho_b^2 ) . grad_a W~_ab
//              + g + f_wall,a
// over fluid and fibre neighbours b (Pi: artificial viscosity, T: tensile correction), and
// the position rate dr_a/dt = v_a + eps sum_b (m_b / rho_ab) (v_b - v_a) W_ab / S_a (XSPH,
// S_a = sum_b (m_b / rho_b) W_ab the Shepard sum of pass 1, self term included).
//
// XSPH's sum is normalised by S_a whatever the kernel correction, so that dr_a/dt is
// v_a moved a fraction eps (S_a - V_a W(0)) / S_a < eps <= 1 of the way to the kernel mean of
// the neighbours' velocities, never past it (to within the density variation: the weights
// take rho_ab where S_a takes rho_b). Unnormalised, the weights sum to S_a - V_a W(0),
// about 1 in the mortar lattice but up to ~2.2 at fibre particles (each carries a mortar
// particle's volume, model.md section 5, while they sit r0_f = dx/2 or closer apart): with
// eps = 0.5 such a particle then moved against its own velocity relative to its neighbours,
// which turns a stretched fibre link into a growing mode (the U-box's 35-100 m/s spikes).
// Repulsive boundary particles act only through f_wall (repulsion and friction,
// boundary/wall_force), summed over a's entries in the fluid-to-wall neighbour list, their
// fields read from packed rows (boundary/packed_walls.hpp).
// Dummy walls (walls.md section 1, boundary/dummy_walls.hpp) are neighbours w from their
// own list: the pressure term m_w (P_a/rho_a^2 + P_w/rho_w^2 + Pi_aw + T_aw) grad_a W~ with
// the a side's correction for both sides (a dummy has no L_w), Pi at the wall's own
// velocity, and the viscous term in the pair form at v*_w with mu_w = mu_a, whatever
// viscous_form (walls.md: "the pair viscosity"); with the implicit step that coupling goes
// into the wall slots of its coefficients (known velocity v*_w, frozen at the evaluation:
// the system stays symmetric). XSPH takes fluid neighbours only. With one wall model the
// other's list is empty.
// A neighbour's P_b/rho_b^2, tau_b/rho_b^2 and mu_eff,b come from its row of the pass-2
// terms that pass 1 wrote (solver/force_terms.hpp).
//
// Kernel correction: with `shepard` every gradient is grad_a W / S_a, with `none` it is
// grad_a W; both are one factor per particle, applied after the sums. With `gradient`
// the a-side terms use L_a grad W and the b-side terms L_b grad W (model.md section 3);
// the pair terms Pi and T, which belong to neither side, use the mean (L_a + L_b)/2.
//
// The viscous term (ViscousTerm): the stress divergence above; or the pair form
// sum_b m_b g_ab (v_b - v_a) of solver/pair_viscosity.hpp (raw kernel, uncorrected); or
// none, when the implicit step adds it (and then the wall model comes without friction:
// solver/viscous_system.hpp takes both). With `implicit` the pass writes that step's
// coefficients as it walks the same pairs and boundary neighbours
// (solver/viscous_coefficients.hpp), so that no second walk computes them again.
#include <algorithm>
#include <array>

#include <Eigen/Dense>

#include "boundary/packed_walls.hpp"
#include "boundary/wall_force.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"
#include "solver/fluid_fields.hpp"
#include "solver/force_terms.hpp"
#include "solver/pair_viscosity.hpp"
#include "solver/solver_settings.hpp"
#include "solver/viscous_coefficients.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/equation_of_state.hpp"
#include "sph/pair_loop.hpp"
#include "sph/tensile_correction.hpp"

namespace ecc {

enum class ViscousTerm { stress_divergence, pair, implicit };

// What pass 2 needs besides the particles: the material and pair-term models and the
// boundary. `tensile_weight` is 1 with the tensile correction and 0 without.
template <int D>
struct ForceModels {
    TaitEquationOfState eos;
    MonaghanArtificialViscosity viscosity;
    TensileCorrection tensile;
    Real tensile_weight;
    Real xsph_epsilon;
    WallForceModel<D> wall;
    std::array<Real, D> body_force; // gravity (or a driving acceleration), m/s^2
    WallForceModel<D> friction;     // the implicit step's wall friction (`wall` has nu_w = 0)
};

namespace detail {

template <int D, class T>
struct ForceSums {
    std::array<T, D> raw_gradient;  // sum m_b g
    std::array<T, D> raw_pair_term; // sum m_b (Pi + T) g (a side's share)
    std::array<T, D> b_side;        // sum m_b [-(P_b/rho_b^2 + share Pi) gb + tau_b/rho_b^2 gb]
    std::array<T, D> xsph;          // sum m_b / rho_ab (v_b - v_a) W
    std::array<T, D> pair_viscous;  // sum m_b g_ab (v_b - v_a) (pair form)
    T pair_rate;                    // max of v_ab . r_ab / (r_ab^2 + 0.01 h^2)
    ForceSums() : pair_rate(T(0)) {
        raw_gradient.fill(T(0));
        raw_pair_term.fill(T(0));
        b_side.fill(T(0));
        xsph.fill(T(0));
        pair_viscous.fill(T(0));
    }
};

} // namespace detail

template <int D, class Kernel, KernelCorrection Correction, ViscousTerm Viscous>
void force_pass(Particles& p, FluidFields<D>& f, const CellGrid<D>& grid,
                const NeighbourList<D>& neighbours, const pair_loop::PackedNeighbours<D>& packed,
                const PackedForceTerms<D>& terms, const NeighbourList<D>& wall_neighbours,
                const PackedWalls<D>& walls, const DummyNeighbours<D>& dummies, const Kernel& w,
                const ForceModels<D>& m, AlignedVector<Real>& pair_rate,
                ViscousCoefficients<D>& implicit) {
    using pair_loop::Batch;
    using pair_loop::load;
    using pair_loop::total;
    constexpr bool matrix_correction = Correction == KernelCorrection::gradient;
    // The share of the pair terms on the a side (the rest goes with L_b on the b side).
    constexpr Real a_share = matrix_correction ? 0.5 : 1.0;
    constexpr bool stress_divergence = Viscous == ViscousTerm::stress_divergence;
    constexpr bool implicit_viscous = Viscous == ViscousTerm::implicit;
    if constexpr (implicit_viscous) {
        implicit.prepare(neighbours, p.size());
    }
    const Real support2 = w.support_radius() * w.support_radius();
    const Real eta2 = 0.0025 * support2; // 0.01 h^2

    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t) {
        std::array<Real, D> xa, va;
        for (int d = 0; d < D; ++d) {
            xa[d] = p.x[d][a];
            va[d] = p.v[d][a];
        }
        const Real rho_a = p.rho[a];
        const auto own = load_force_terms<Real>(terms, a);
        const Real c_a = m.eos.sound_speed(rho_a);
        const Real tensile_a =
            m.tensile_weight * TensileCorrection::particle_coefficient(own.pressure_term);

        detail::ForceSums<D, Batch> batch_sums;
        // for_each_neighbour runs over a's entries in order: entry is that of b's lane 0.
        std::size_t entry = neighbours.start(a);
        const std::size_t end = neighbours.start(a + 1);
        Batch batch_pair_sum(Real(0));
        pair_loop::for_each_neighbour(
            neighbours, a, [&](const pair_loop::Gathered& b, const auto& shift) {
                using T = pair_loop::Batch;
                auto& s = batch_sums;
                std::array<T, D> r, dv;
                T r2(0), v_dot_r(0);
                const auto nb = pair_loop::load_fields<T>(packed, b);
                const auto tb = load_force_terms<T>(terms, b);
                for (int d = 0; d < D; ++d) {
                    r[d] = T(xa[d] - shift[d]) - nb.x[d];
                    dv[d] = nb.v[d] - T(va[d]);
                    r2 = r2 + r[d] * r[d];
                    v_dot_r = v_dot_r - dv[d] * r[d]; // v_ab . r_ab, v_ab = v_a - v_b
                }
                const T distance = xsimd::sqrt(r2);
                const T kernel = w.value(distance);
                const T factor = w.gradient_factor(distance);
                const T mass = nb.mass;
                const T rho_b = nb.rho;

                const T pi =
                    m.viscosity.pi(v_dot_r, r2, T(c_a), m.eos.sound_speed(rho_b), T(rho_a), rho_b);
                const T tensile = m.tensile.pair_term(
                    kernel, T(tensile_a),
                    T(m.tensile_weight) *
                        TensileCorrection::particle_coefficient(tb.pressure_term));
                const T pair_term = pi + tensile;

                std::array<T, D> g, gb;
                for (int d = 0; d < D; ++d) {
                    g[d] = factor * r[d];
                }
                if constexpr (matrix_correction) {
                    for (int i = 0; i < D; ++i) {
                        gb[i] = T(0);
                        for (int j = 0; j < D; ++j) {
                            gb[i] = gb[i] + load<T>(*f.correction[i * D + j], b) * g[j];
                        }
                    }
                } else {
                    gb = g;
                }
                const T pressure_b = tb.pressure_term + T(1 - a_share) * pair_term;
                const T xsph_weight = mass / (T(0.5) * (T(rho_a) + rho_b)) * kernel;
                T pair_viscous(0);
                if constexpr (Viscous == ViscousTerm::pair) {
                    pair_viscous = mass * pair_viscous_coupling(T(own.mu_eff), tb.mu_eff, T(rho_a),
                                                                rho_b, factor, r2, eta2);
                }
                if constexpr (implicit_viscous) { // m_a m_b g_ab
                    const T coupling = T(p.mass[a]) * mass *
                                       pair_viscous_coupling(T(own.mu_eff), tb.mu_eff, T(rho_a),
                                                             rho_b, factor, r2, eta2);
                    const T weight = simd::select(r2 < T(support2) && r2 > T(0), coupling, T(0));
                    // The list's last batch is padded (pair_loop::for_each_neighbour): only
                    // its entries of a are stored.
                    const std::size_t entries = std::min(simd::lanes, end - entry);
                    if (entries == simd::lanes) {
                        weight.store_unaligned(implicit.pair.data() + entry);
                    } else {
                        for (std::size_t l = 0; l < entries; ++l) {
                            implicit.pair[entry + l] = weight.get(l);
                        }
                    }
                    batch_pair_sum = batch_pair_sum + weight;
                    entry += entries;
                }
                for (int i = 0; i < D; ++i) {
                    T viscous_b(0);
                    if constexpr (stress_divergence) {
                        for (int j = 0; j < D; ++j) {
                            viscous_b = viscous_b + tb.stress_term[stress_index<D>(i, j)] * gb[j];
                        }
                    }
                    if constexpr (Viscous == ViscousTerm::pair) {
                        s.pair_viscous[i] = s.pair_viscous[i] + pair_viscous * dv[i];
                    }
                    s.raw_gradient[i] = s.raw_gradient[i] + mass * g[i];
                    s.raw_pair_term[i] = s.raw_pair_term[i] + mass * pair_term * g[i];
                    s.b_side[i] = s.b_side[i] + mass * (viscous_b - pressure_b * gb[i]);
                    s.xsph[i] = s.xsph[i] + xsph_weight * dv[i];
                }
                s.pair_rate =
                    xsimd::max(s.pair_rate, simd::select(r2 < T(support2),
                                                         m.viscosity.pair_rate(v_dot_r, r2), T(0)));
            });

        // Dummy walls: the a side's gradient sum, their b side and viscous term.
        std::array<Batch, D> dummy_gradient, dummy_side, dummy_viscous, dummy_pull;
        for (auto* sum : {&dummy_gradient, &dummy_side, &dummy_viscous, &dummy_pull}) {
            sum->fill(Batch(Real(0)));
        }
        Batch dummy_coupling(Real(0));
        pair_loop::for_each_neighbour(
            dummies.list, a, [&](const pair_loop::Gathered& k, const auto& shift) {
                using T = pair_loop::Batch;
                const auto nw = pair_loop::load_fields<T>(dummies.rows, k);
                const auto tw = pair_loop::load_row<typename DummyTerms<D>::template Fields<T>>(
                    dummies.terms, k);
                std::array<T, D> r;
                T r2(0), v_dot_r(0);
                for (int d = 0; d < D; ++d) {
                    r[d] = T(xa[d] - shift[d]) - nw.x[d];
                    r2 = r2 + r[d] * r[d];
                    v_dot_r = v_dot_r + (T(va[d]) - tw.wall_velocity[d]) * r[d];
                }
                const T distance = xsimd::sqrt(r2);
                const T kernel = w.value(distance);
                const T factor = w.gradient_factor(distance);
                const T mass = nw.mass;
                const T pi = m.viscosity.pi(v_dot_r, r2, T(c_a), m.eos.sound_speed(nw.rho),
                                            T(rho_a), nw.rho);
                const T tensile = m.tensile.pair_term(
                    kernel, T(tensile_a),
                    T(m.tensile_weight) *
                        TensileCorrection::particle_coefficient(tw.pressure_term));
                const T b_term = tw.pressure_term + pi + tensile;
                const T coupling = mass * pair_viscous_coupling(T(own.mu_eff), T(own.mu_eff),
                                                                T(rho_a), nw.rho, factor, r2, eta2);
                for (int d = 0; d < D; ++d) {
                    const T g = factor * r[d];
                    dummy_gradient[d] = dummy_gradient[d] + mass * g;
                    dummy_side[d] = dummy_side[d] - mass * b_term * g;
                    dummy_viscous[d] = dummy_viscous[d] + coupling * (nw.v[d] - T(va[d]));
                    dummy_pull[d] = dummy_pull[d] + coupling * nw.v[d];
                }
                dummy_coupling = dummy_coupling + coupling;
                batch_sums.pair_rate = xsimd::max(
                    batch_sums.pair_rate,
                    simd::select(r2 < T(support2), m.viscosity.pair_rate(v_dot_r, r2), T(0)));
            });

        // The a-side correction: L_a, or the scalar 1/S_a (shepard) or 1 (none).
        using Vector = Eigen::Matrix<Real, D, 1>;
        using Matrix = Eigen::Matrix<Real, D, D>;
        Matrix l = Matrix::Identity();
        if constexpr (matrix_correction) {
            for (int k = 0; k < D * D; ++k) {
                l(k / D, k % D) = (*f.correction[k])[a];
            }
        } else if constexpr (Correction == KernelCorrection::shepard) {
            l /= f.shepard[a];
        }
        Vector gradient_sum, pair_sum, b_side;
        for (int i = 0; i < D; ++i) {
            gradient_sum(i) = total(batch_sums.raw_gradient[i]);
            pair_sum(i) = total(batch_sums.raw_pair_term[i]);
            b_side(i) = total(batch_sums.b_side[i]);
        }
        if constexpr (!matrix_correction) {
            b_side = l * b_side; // the b side shares the a side's factor
        }
        const Vector corrected = l * gradient_sum;
        // The viscous acceleration (0 when the implicit step adds it).
        Vector viscous = Vector::Zero();
        if constexpr (stress_divergence) {
            Matrix tau_a;
            for (int i = 0; i < D; ++i) {
                for (int j = 0; j < D; ++j) {
                    tau_a(i, j) = own.stress_term[stress_index<D>(i, j)];
                }
            }
            viscous = tau_a * corrected;
        } else if constexpr (Viscous == ViscousTerm::pair) {
            for (int i = 0; i < D; ++i) {
                viscous(i) = total(batch_sums.pair_viscous[i]);
            }
        }
        Vector acceleration =
            -own.pressure_term * corrected + viscous - a_share * (l * pair_sum) + b_side;
        if (dummies.list.start(a + 1) != dummies.list.start(a)) {
            Vector dummy_a_side, dummy_b_side, dummy_shear;
            for (int i = 0; i < D; ++i) {
                dummy_a_side(i) = total(dummy_gradient[i]);
                dummy_b_side(i) = total(dummy_side[i]);
                dummy_shear(i) = total(dummy_viscous[i]);
            }
            acceleration += l * (dummy_b_side - own.pressure_term * dummy_a_side);
            if constexpr (!implicit_viscous) {
                acceleration += dummy_shear;
            }
        }

        // Walls: a's boundary neighbours (the wall list; exactly 0 from those beyond reach).
        WallForceTarget<D> target;
        target.position = xa;
        target.velocity = va;
        target.sound_speed = c_a;
        target.volume = p.mass[a] / rho_a;
        std::array<Batch, D> wall_batch, friction_pull;
        wall_batch.fill(Batch(Real(0)));
        friction_pull.fill(Batch(Real(0)));
        Batch friction_sum(Real(0));
        pair_loop::for_each_neighbour(
            wall_neighbours, a, [&](const pair_loop::Gathered& k, const auto& shift) {
                using T = pair_loop::Batch;
                const auto wall = wall_image<D, T>(walls, k, shift);
                const auto push = m.wall.acceleration(w, target, wall);
                for (int d = 0; d < D; ++d) {
                    wall_batch[d] = wall_batch[d] + push[d];
                }
                if constexpr (implicit_viscous) { // |c_ak| and |c_ak| v_k
                    const T drag = -wall.acting * m.friction.friction(w, target, wall);
                    friction_sum = friction_sum + drag;
                    for (int d = 0; d < D; ++d) {
                        friction_pull[d] = friction_pull[d] + drag * wall.velocity[d];
                    }
                }
            });
        if constexpr (implicit_viscous) { // the repulsive wall's friction or the dummies'
            implicit.pair_sum[a] = total(batch_pair_sum);
            implicit.friction[a] = p.mass[a] * (total(friction_sum) + total(dummy_coupling));
            for (int d = 0; d < D; ++d) {
                implicit.friction_pull[d][a] =
                    p.mass[a] * (total(friction_pull[d]) + total(dummy_pull[d]));
            }
        }

        for (int d = 0; d < D; ++d) {
            (*f.dv[d])[a] = acceleration(d) + total(wall_batch[d]) + m.body_force[d];
            (*f.dx[d])[a] = va[d] + m.xsph_epsilon * total(batch_sums.xsph[d]) / f.shepard[a];
        }
        pair_rate[a] = pair_loop::largest(batch_sums.pair_rate);
    });
}

} // namespace ecc
