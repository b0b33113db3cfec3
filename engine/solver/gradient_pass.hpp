#pragma once
// Pass 1 of an evaluation (model.md section 3): for every fluid or fibre particle a, over
// its fluid and fibre neighbours b,
//   S_a = sum_b V_b W_ab                                  (Shepard sum, a included)
//   M_a = sum_b V_b grad_a W_ab (x) (r_b - r_a)           (gradient correction only)
//   (dv_i/dx_j)_a = sum_b V_b (v_b - v_a)_i (grad_a W~_ab)_j      (velocity gradient)
//   d rho_a/dt    = sum_b m_b v_ab . grad_a W~_ab                   (continuity)
// with V_b = m_b/rho_b and grad_a W~ = L_a grad_a W, L_a = I/S_a (shepard), M_a^-1
// (gradient; symmetrised, I where ill-conditioned) or I (none). L_a is the same for every
// b, so the raw sums are gathered and L_a applied once per particle. Then the shear rate,
// mu_eff from the rheology law, and the viscous stress tau = mu_eff E (model.md section 2),
// which goes with P_a/rho_a^2 into a's row of the pass-2 terms (solver/force_terms.hpp).
//
// Dummy walls (walls.md section 1) are neighbours b as the fluid's are, from their own
// list and rows (boundary/dummy_walls.hpp: V_w = m_w / rho_w, the velocity v*_w), in every
// sum above; with repulsive walls their list is empty. Density diffusion
// (sph/density_diffusion.hpp) adds to the continuity equation, over fluid and fibre
// neighbours only.
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "boundary/dummy_walls.hpp"
#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"
#include "solver/fluid_fields.hpp"
#include "solver/force_terms.hpp"
#include "solver/solver_settings.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/pair_loop.hpp"
#include "sph/rheology.hpp"

namespace ecc {

namespace detail {

template <int D, class T>
struct GradientSums {
    T shepard = T(0);
    std::array<std::array<T, D>, D> moment{};   // M_ij
    std::array<std::array<T, D>, D> velocity{}; // sum V_b (v_b - v_a)_i g_j
    // Continuity: with the gradient correction the matrix sum m_b (v_b - v_a)_i g_j, which
    // L_a contracts; with a scalar L_a (shepard, none) only its trace is needed.
    std::array<std::array<T, D>, D> mass{};
    T mass_trace = T(0); // sum m_b (v_b - v_a) . g
    GradientSums() {
        for (auto* m : {&moment, &velocity, &mass}) {
            for (auto& row : *m) {
                row.fill(T(0));
            }
        }
    }
};

// L_a from the raw sums (model.md section 3, "Kernel correction").
template <int D>
Eigen::Matrix<Real, D, D> correction_matrix(KernelCorrection c, Real shepard,
                                            const Eigen::Matrix<Real, D, D>& moment) {
    using Matrix = Eigen::Matrix<Real, D, D>;
    switch (c) {
    case KernelCorrection::shepard:
        return Matrix::Identity() / shepard;
    case KernelCorrection::none:
        return Matrix::Identity();
    case KernelCorrection::gradient: {
        const Matrix symmetric = 0.5 * (moment + moment.transpose());
        Eigen::SelfAdjointEigenSolver<Matrix> eigen;
        eigen.computeDirect(symmetric, Eigen::EigenvaluesOnly);
        const auto& lambda = eigen.eigenvalues(); // ascending
        // Well conditioned: positive definite with condition number below 10 (near a free
        // surface M loses rank in the normal direction; there L = I, as model.md says).
        if (lambda(0) > 0.1 * lambda(D - 1) && lambda(0) > 0) {
            return symmetric.inverse();
        }
        return Matrix::Identity();
    }
    }
    return Matrix::Identity();
}

} // namespace detail

template <int D, class Kernel, KernelCorrection Correction, class Law>
void gradient_pass(Particles& p, FluidFields<D>& f, const CellGrid<D>& grid,
                   const NeighbourList<D>& neighbours, const pair_loop::PackedNeighbours<D>& packed,
                   const DummyNeighbours<D>& dummies, const DensityDiffusionTerm& diffusion,
                   const Kernel& w, const Law& law, PackedForceTerms<D>& terms) {
    using pair_loop::load;
    using pair_loop::total;
    constexpr bool with_moment = Correction == KernelCorrection::gradient;
    const bool diffuse = diffusion.coefficient > 0;
    pair_loop::for_each_particle(grid, [&](ParticleIndex a, std::size_t) {
        std::array<Real, D> xa, va;
        for (int d = 0; d < D; ++d) {
            xa[d] = p.x[d][a];
            va[d] = p.v[d][a];
        }
        const Real rho_a = p.rho[a];
        detail::GradientSums<D, pair_loop::Batch> batch_sums;
        pair_loop::Batch diffusion_sum(Real(0));
        // One pair body for the fluid's neighbours and the dummies (Diffuse: fluid only).
        auto pair_body = [&]<bool Diffuse>(const pair_loop::PackedNeighbours<D>& rows,
                                           const pair_loop::Gathered& b, const auto& shift) {
            using T = pair_loop::Batch;
            auto& s = batch_sums;
            std::array<T, D> r;
            T r2(0);
            const auto nb = pair_loop::load_fields<T>(rows, b);
            for (int d = 0; d < D; ++d) {
                r[d] = T(xa[d] - shift[d]) - nb.x[d];
                r2 = r2 + r[d] * r[d];
            }
            const T distance = xsimd::sqrt(r2);
            const T mass = nb.mass;
            const T volume = mass / nb.rho;
            s.shepard = s.shepard + volume * w.value(distance);
            const T factor = w.gradient_factor(distance);
            std::array<T, D> g; // grad_a W_ab = F (r_a - r_b)
            for (int d = 0; d < D; ++d) {
                g[d] = factor * r[d];
            }
            for (int i = 0; i < D; ++i) {
                const T dv = nb.v[i] - T(va[i]);
                for (int j = 0; j < D; ++j) {
                    s.velocity[i][j] = s.velocity[i][j] + volume * dv * g[j];
                    if constexpr (with_moment) {
                        s.mass[i][j] = s.mass[i][j] + mass * dv * g[j];
                        s.moment[i][j] = s.moment[i][j] - volume * g[i] * r[j];
                    }
                }
                if constexpr (!with_moment) {
                    s.mass_trace = s.mass_trace + mass * dv * g[i];
                }
            }
            if constexpr (Diffuse) {
                diffusion_sum = diffusion_sum +
                                diffusion.pair_term(T(rho_a), nb.rho, r[D - 1], factor, r2, volume);
            }
        };
        if (diffuse) {
            pair_loop::for_each_neighbour(neighbours, a, [&](const auto& b, const auto& shift) {
                pair_body.template operator()<true>(packed, b, shift);
            });
        } else {
            pair_loop::for_each_neighbour(neighbours, a, [&](const auto& b, const auto& shift) {
                pair_body.template operator()<false>(packed, b, shift);
            });
        }
        pair_loop::for_each_neighbour(dummies.list, a, [&](const auto& b, const auto& shift) {
            pair_body.template operator()<false>(dummies.rows, b, shift);
        });

        using Matrix = Eigen::Matrix<Real, D, D>;
        Matrix moment = Matrix::Zero(), velocity, mass = Matrix::Zero();
        for (int i = 0; i < D; ++i) {
            for (int j = 0; j < D; ++j) {
                velocity(i, j) = total(batch_sums.velocity[i][j]);
                if constexpr (with_moment) {
                    moment(i, j) = total(batch_sums.moment[i][j]);
                    mass(i, j) = total(batch_sums.mass[i][j]);
                }
            }
        }
        const Real shepard = total(batch_sums.shepard);
        const Matrix l = detail::correction_matrix<D>(Correction, shepard, moment);
        const Matrix gradient = velocity * l.transpose();

        f.shepard[a] = shepard;
        if constexpr (with_moment) {
            for (int k = 0; k < D * D; ++k) {
                (*f.correction[k])[a] = l(k / D, k % D);
            }
        }
        // v_ab = -(v_b - v_a): d rho/dt = -sum_ij L_ij sum_b m_b (v_b - v_a)_i g_j.
        if constexpr (with_moment) {
            f.drho[a] = -(l.array() * mass.array()).sum();
        } else { // L_a = l_00 I
            f.drho[a] = -l(0, 0) * total(batch_sums.mass_trace);
        }
        if (diffuse) {
            f.drho[a] += diffusion.coefficient * total(diffusion_sum);
        }

        VelocityGradient<D> grad;
        for (int i = 0; i < D; ++i) {
            for (int j = 0; j < D; ++j) {
                grad[i][j] = gradient(i, j);
            }
        }
        const Real gdot = shear_rate<D>(grad);
        const Real mu = law.mu_eff(gdot);
        f.shear_rate[a] = gdot;
        f.mu_eff[a] = mu;
        const Real inv_rho2 = 1 / (rho_a * rho_a);
        std::array<Real, PackedForceTerms<D>::stress_components> tau;
        for (int i = 0; i < D; ++i) {
            for (int j = i; j < D; ++j) {
                tau[stress_index<D>(i, j)] = mu * (gradient(i, j) + gradient(j, i)) * inv_rho2;
            }
        }
        terms.write(a, p.p[a] * inv_rho2, tau, mu);
    });
}

} // namespace ecc
