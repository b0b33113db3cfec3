#include "fibres/implicit_links.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

// GCC 12's false -Wmaybe-uninitialized inside its avx512fintrin.h, where Eigen's AVX-512
// packets inline (the Cholesky pivots; see calibration/least_squares.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "fibres/link_forces.hpp"

namespace ecc {
namespace {

// The first link of every chain, and links.size() at the end.
std::vector<std::size_t> chain_starts(const FibreLinks& links) {
    std::vector<std::size_t> starts;
    for (std::size_t k = 0; k < links.size(); ++k) {
        if (k == 0 || links[k - 1].j != links[k].i) {
            starts.push_back(k);
        }
    }
    starts.push_back(links.size());
    return starts;
}

// One chain of links first .. last - 1: nodes 0 .. n - 1 (node k + 1 is link k's end).
template <int D>
void solve_chain(Particles& p, const FibreLinks& links, std::size_t first, std::size_t last,
                 Real axial_stiffness, const std::array<Real, D>& periods, Real tau) {
    using Block = Eigen::Matrix<Real, D, D>;
    using Vector = Eigen::Matrix<Real, D, 1>;
    const std::size_t n = last - first + 1;
    auto node = [&](std::size_t k) { return k == 0 ? links[first].i : links[first + k - 1].j; };
    auto velocity = [&](std::size_t k) {
        Vector v;
        for (int d = 0; d < D; ++d) {
            v[d] = p.v[d][node(k)];
        }
        return v;
    };

    // Link k: its stiffness K_k and its tension on node k (toward node k + 1).
    std::vector<Block> stiffness(n - 1);
    std::vector<Vector> tension(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const FibreLink& link = links[first + k];
        Vector r;
        for (int d = 0; d < D; ++d) {
            r[d] = p.x[d][link.j] - p.x[d][link.i];
            if (periods[d] > 0) {
                r[d] -= periods[d] * std::round(r[d] / periods[d]);
            }
        }
        const Real length = r.norm();
        const Real t = link_tension(length, link.rest_length, axial_stiffness);
        if (t == 0) { // slack (or exactly at rest): no force, no stiffness
            stiffness[k].setZero();
            tension[k].setZero();
            continue;
        }
        const Vector u = r / length;
        const Block along = u * u.transpose();
        stiffness[k] = axial_stiffness / link.rest_length *
                       (along + (1 - link.rest_length / length) * (Block::Identity() - along));
        tension[k] = t * u;
    }

    // (M + tau^2 L) dv = tau F - tau^2 L v: diagonal blocks, the off-diagonal ones are
    // -tau^2 K_k between nodes k and k + 1; forward elimination, then back substitution.
    const Real tau2 = tau * tau;
    std::vector<Eigen::LLT<Block>> pivot(n); // Cholesky of the eliminated diagonal blocks
    std::vector<Vector> rhs(n);
    for (std::size_t k = 0; k < n; ++k) {
        Block diagonal = p.mass[node(k)] * Block::Identity();
        Vector b = Vector::Zero();
        const Vector v = velocity(k);
        if (k > 0) { // link k - 1 from node k - 1 to k
            diagonal += tau2 * stiffness[k - 1];
            b += -tau * tension[k - 1] - tau2 * stiffness[k - 1] * (v - velocity(k - 1));
        }
        if (k + 1 < n) { // link k from node k to k + 1
            diagonal += tau2 * stiffness[k];
            b += tau * tension[k] - tau2 * stiffness[k] * (v - velocity(k + 1));
        }
        if (k > 0) { // eliminate node k - 1: off-diagonal B = -tau^2 K_(k-1), symmetric
            const Block coupling = -tau2 * stiffness[k - 1];
            const Block gain = pivot[k - 1].solve(coupling).transpose(); // B P^-1, both symmetric
            diagonal -= gain * coupling;
            b -= gain * rhs[k - 1];
        }
        pivot[k].compute(diagonal);
        rhs[k] = b;
    }
    Vector next = Vector::Zero();
    for (std::size_t k = n; k-- > 0;) {
        Vector b = rhs[k];
        if (k + 1 < n) {
            b += tau2 * stiffness[k] * next; // - B dv_(k+1), B = -tau^2 K_k
        }
        const Vector dv = pivot[k].solve(b);
        for (int d = 0; d < D; ++d) {
            p.v[d][node(k)] += dv[d];
        }
        next = dv;
    }
}

} // namespace

template <int D>
void apply_implicit_link_step(Particles& p, Real axial_stiffness,
                              const std::array<Real, D>& periods, Real tau) {
    if (p.links.empty()) {
        return;
    }
    const std::vector<std::size_t> starts = chain_starts(p.links);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, starts.size() - 1, 64),
                      [&](const tbb::blocked_range<std::size_t>& chains) {
                          for (std::size_t c = chains.begin(); c != chains.end(); ++c) {
                              solve_chain<D>(p, p.links, starts[c], starts[c + 1], axial_stiffness,
                                             periods, tau);
                          }
                      });
}

template void apply_implicit_link_step<2>(Particles&, Real, const std::array<Real, 2>&, Real);
template void apply_implicit_link_step<3>(Particles&, Real, const std::array<Real, 3>&, Real);

} // namespace ecc
