#pragma once
// Jacobi-preconditioned conjugate gradient for D systems A x_d = b_d that share one
// symmetric positive definite matrix A (the components of the implicit viscous step,
// solver/viscous_system.hpp), matrix-free: the System supplies one row of A at a time,
//
//   system.size()                                  rows n
//   System::stride                                 S >= D, components per row in x
//   system.row(a, x, y)       y_d = (A x_d)_a      for d < D (x interleaved: x_d of row b
//                                                  at x[S b + d], x[S b + D ...] = 0)
//   system.inverse_diagonal(a)                     1 / A_aa
//
// The iterates are kept interleaved, so that a row's product reads each neighbour's D
// components from one place (one cache line) rather than from D arrays; S > D pads them
// to a vector's width (ViscousSystem: 4 in 3D).
// The D recurrences run in lockstep, each with its own alpha and beta (the Krylov space
// of each component), so one sweep over the matrix serves all D. They stop together when
//   sqrt(sum_d |b_d - A x_d|^2) <= tolerance sqrt(sum_d |b_d|^2)
// (the recursively updated residual), or at the iteration cap; iterations count the
// products with A. Every dot product is summed in fixed blocks of rows, each block in
// index order and the blocks' partial sums in block order, so the result does not depend
// on the number of threads (the blocks run under TBB).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/aligned_vector.hpp"
#include "core/real.hpp"

namespace ecc {

struct ConjugateGradientResult {
    int iterations = 0;
    Real relative_residual = 0; // the stopping measure above; 0 for b = 0
    bool converged = false;
};

template <int D>
class ConjugateGradient {
public:
    // Solves A x_d = b_d; x holds the initial guess (the warm start) and gets the solution
    // (the last iterate if the cap is reached). A non-finite residual ends the solve as
    // failed at once.
    template <class System>
    ConjugateGradientResult solve(const System& system, const std::array<const Real*, D>& b,
                                  const std::array<Real*, D>& x, Real tolerance,
                                  int max_iterations) {
        constexpr int stride = System::stride;
        const std::size_t n = system.size();
        resize(n, stride * n);
        Real* xi = x_.data();
        Real* r = r_.data();
        Real* p = p_.data();
        Real* q = q_.data();
        for_blocks(n, [&](std::size_t a) {
            for (int d = 0; d < D; ++d) {
                xi[stride * a + d] = x[d][a];
            }
            for (int d = D; d < stride; ++d) { // the padding the rows read: 0
                xi[stride * a + d] = p[stride * a + d] = 0;
            }
        });
        // r = b - A x, p = z = M^-1 r.
        const Sums start = block_sums(n, [&](std::size_t a, Sums& s) {
            std::array<Real, D> ax;
            system.row(a, xi, ax);
            const Real inverse = system.inverse_diagonal(a);
            for (int d = 0; d < D; ++d) {
                const Real residual = b[d][a] - ax[d];
                r[stride * a + d] = residual;
                p[stride * a + d] = inverse * residual;
                s[d] += residual * p[stride * a + d]; // r.z
                s[D + d] += residual * residual;      // r.r
                s[2 * D + d] += b[d][a] * b[d][a];    // b.b
            }
        });
        Real rhs_norm2 = 0, residual_norm2 = 0;
        std::array<Real, D> rz;
        for (int d = 0; d < D; ++d) {
            rz[d] = start[d];
            residual_norm2 += start[D + d];
            rhs_norm2 += start[2 * D + d];
        }
        ConjugateGradientResult result;
        if (rhs_norm2 == 0) { // the solution is 0
            for (int d = 0; d < D; ++d) {
                std::fill(x[d], x[d] + n, Real(0));
            }
            result.converged = true;
            return result;
        }
        result.relative_residual = std::sqrt(residual_norm2 / rhs_norm2);
        while (std::isfinite(result.relative_residual) && result.relative_residual > tolerance &&
               result.iterations < max_iterations) {
            // q = A p, alpha = r.z / p.q.
            const Sums pq = block_sums(n, [&](std::size_t a, Sums& s) {
                std::array<Real, D> ap;
                system.row(a, p, ap);
                for (int d = 0; d < D; ++d) {
                    q[stride * a + d] = ap[d];
                    s[d] += p[stride * a + d] * ap[d];
                }
            });
            std::array<Real, D> alpha;
            for (int d = 0; d < D; ++d) {
                alpha[d] = pq[d] > 0 ? rz[d] / pq[d] : Real(0);
            }
            // x += alpha p, r -= alpha q, and the new r.z and r.r.
            const Sums updated = block_sums(n, [&](std::size_t a, Sums& s) {
                const Real inverse = system.inverse_diagonal(a);
                for (int d = 0; d < D; ++d) {
                    const std::size_t i = stride * a + d;
                    xi[i] += alpha[d] * p[i];
                    r[i] -= alpha[d] * q[i];
                    s[d] += r[i] * r[i] * inverse;
                    s[D + d] += r[i] * r[i];
                }
            });
            std::array<Real, D> beta;
            residual_norm2 = 0;
            for (int d = 0; d < D; ++d) {
                beta[d] = rz[d] > 0 ? updated[d] / rz[d] : Real(0);
                rz[d] = updated[d];
                residual_norm2 += updated[D + d];
            }
            // p = z + beta p.
            for_blocks(n, [&](std::size_t a) {
                const Real inverse = system.inverse_diagonal(a);
                for (int d = 0; d < D; ++d) {
                    p[stride * a + d] = inverse * r[stride * a + d] + beta[d] * p[stride * a + d];
                }
            });
            ++result.iterations;
            result.relative_residual = std::sqrt(residual_norm2 / rhs_norm2);
        }
        for_blocks(n, [&](std::size_t a) {
            for (int d = 0; d < D; ++d) {
                x[d][a] = xi[stride * a + d];
            }
        });
        result.converged = result.relative_residual <= tolerance;
        return result;
    }

private:
    static constexpr std::size_t block_size = 2048; // rows per reduction block (fixed)
    using Sums = std::array<Real, 3 * D>;

    void resize(std::size_t rows, std::size_t length) {
        for (AlignedVector<Real>* v : {&x_, &r_, &p_, &q_}) {
            v->resize(length);
        }
        partial_.resize((rows + block_size - 1) / block_size);
    }

    template <class PerRow>
    static void for_blocks(std::size_t n, PerRow&& per_row) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, block_size),
                          [&](const tbb::blocked_range<std::size_t>& rows) {
                              for (std::size_t a = rows.begin(); a != rows.end(); ++a) {
                                  per_row(a);
                              }
                          });
    }

    // Runs per_row(a, sums) over fixed blocks of rows and returns the sums, added block by
    // block in order.
    template <class PerRow>
    Sums block_sums(std::size_t n, PerRow&& per_row) {
        const std::size_t blocks = partial_.size();
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                              for (std::size_t k = range.begin(); k != range.end(); ++k) {
                                  Sums s{};
                                  const std::size_t end = std::min(n, (k + 1) * block_size);
                                  for (std::size_t a = k * block_size; a != end; ++a) {
                                      per_row(a, s);
                                  }
                                  partial_[k] = s;
                              }
                          });
        Sums total{};
        for (const Sums& s : partial_) {
            for (std::size_t i = 0; i < total.size(); ++i) {
                total[i] += s[i];
            }
        }
        return total;
    }

    AlignedVector<Real> x_, r_, p_, q_; // interleaved, System::stride * n
    std::vector<Sums> partial_;
};

} // namespace ecc
