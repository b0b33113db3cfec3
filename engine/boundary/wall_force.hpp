#pragma once
// The wall force on a fluid or fibre particle a from a boundary particle k (model.md
// section 4): the repulsive force of Rogers & Dalrymple (2008) as SPHysics codes it, scaled
// by alpha_D in 3D, plus the SPHysics wall friction. Both are accelerations.
//
// With r = r_a - r_k, psi = r.n_k, q = psi/(2h), u_perp = (v_a - v_k).n_k:
//   repulsion  alpha_D n_k P(xi) R(psi) eps        if psi > 0 and q < 1
//   friction   (m_a/rho_a) nu_w (r.grad_a W_ak)/(r^2 + 0.01 h^2) (v_a - v_k)
// A particle that has crossed the wall (psi <= 0) gets neither: a thin wall or a bar is
// sampled once per face, and the face it has crossed must not act on it. Every term is
// multiplied by the boundary particle's `acting` flag (0 once its part is removed).
//
// The pair functions are templates on T = Real (one boundary particle) or simd::RealBatch
// (simd::lanes boundary particles), like the kernels: the two cannot disagree. Beyond
// reach() every term is exactly 0, so a loop over candidates needs no mask.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "boundary/boundary_particles.hpp"
#include "core/real.hpp"
#include "core/simd.hpp"

namespace ecc {

// eps_z, the depth factor (model.md section 4): SPHysics's depth correction exactly as
// its 2D code writes it (monaghanBC_2D.f, "Depth Correction", SPHysics guide eq. 2.17),
// with heights measured from `datum` (SPHysics's z = 0: the bottom of the fill):
//   e   = |1 - z_k/H_ref|,   dyn = |v_k|^2 / (2 |g| H_ref)
//   eps_z = 1               if e > 1 - 0.02   (near the bottom, or below the datum)
//         = 0.02 + dyn      else if z_a > H_ref   (a above the fill level)
//         = 0.02 + e + dyn  otherwise
// so it ramps from 0.02 at the fill level to 1 at the bottom. `uniform`: eps_z = 1.
struct DepthRamp {
    enum class Mode { sphysics, uniform };
    Mode mode = Mode::sphysics;
    Real datum = 0;       // m, z of the bottom of the fill
    Real fill_height = 1; // H_ref, m
    Real gravity = 9.81;  // |g|, m/s^2
};

inline constexpr Real depth_factor_minimum = 0.02;

constexpr Real default_wall_viscosity(int dimension) {
    return dimension == 2 ? 0.55 : 0.2;
}

struct WallForceParameters {
    Real smoothing_length = 0;         // h, m
    Real particle_spacing = 0;         // r0 = dx, m (alpha_D = r0/(pi h) in 3D)
    Real reference_sound_speed = 0;    // c0, m/s
    Real sound_speed_coefficient = 10; // coef_c; beta = coef_c / 10
    Real velocity_gain = 20;           // K in eps_u (SPHysics's 2D code uses 40)
    Real wall_viscosity = 0;           // nu_w: default_wall_viscosity(dimension)
    DepthRamp depth;
};

// cos(theta) for 0 <= theta <= pi/2 from its Taylor series through theta^20 (the next
// term is below 2e-17 there): no range reduction, which the window below does not need.
template <class T>
T cosine_to_half_pi(T theta) {
    const T t2 = theta * theta;
    T sum(1);
    for (int n = 20; n >= 2; n -= 2) { // Horner: 1 - t2/(1 2) (1 - t2/(3 4) (1 - ...))
        sum = T(1) - t2 * sum * T(1.0 / ((n - 1) * n));
    }
    return sum;
}

// The tangential window P(xi) = 1/2 (1 + cos(pi |xi|/Db)) = cos^2(pi |xi|/(2 Db)) for
// |xi| < Db, else 0.
template <class T>
T tangential_window(T xi, T spacing) {
    const T ratio = xsimd::abs(xi) / spacing;
    const T c = cosine_to_half_pi(T(0.5 * std::numbers::pi) * xsimd::min(ratio, T(1)));
    return simd::select(ratio < T(1), c * c, T(0));
}

// A: 0.01 c_a^2/(beta^2 h) when approaching or at rest (u_perp <= 0),
//    (0.01 c_a^2/beta^2 - c_a u_perp/beta)/h when moving away (u_perp > 0).
template <class T>
T repulsion_amplitude(T sound_speed, T u_perp, Real beta, Real h) {
    const T at_rest = T(0.01 / (beta * beta)) * sound_speed * sound_speed;
    const T moving_away = at_rest - T(1 / beta) * sound_speed * u_perp;
    return simd::select(u_perp > T(0), moving_away, at_rest) * T(1 / h);
}

// R(psi) = A (1 - q)/sqrt(q), q = psi/(2h) in (0, 1).
template <class T>
T repulsion_profile(T q, T amplitude) {
    return amplitude * (T(1) - q) / xsimd::sqrt(q);
}

// eps_u = 0 if u_perp > 0, else min(K |u_perp|/c0, 1).
template <class T>
T velocity_factor(T u_perp, Real gain, Real sound_speed) {
    return simd::select(u_perp > T(0), T(0),
                        xsimd::min(T(gain / sound_speed) * xsimd::abs(u_perp), T(1)));
}

// eps_z of a boundary particle at height z_k moving at speed^2 speed2_k, acting on a
// particle at height z_a (DepthRamp above).
template <class T>
T depth_factor(const DepthRamp& ramp, T z_k, T z_a, T speed2_k) {
    if (ramp.mode == DepthRamp::Mode::uniform) {
        return T(1);
    }
    const Real inv_height = 1 / ramp.fill_height;
    const T depth = xsimd::abs(T(1) - (z_k - T(ramp.datum)) * T(inv_height));
    const T dynamic_head = speed2_k * T(inv_height / (2 * ramp.gravity));
    const T near_surface = T(depth_factor_minimum) + dynamic_head;
    const T below_surface =
        simd::select(z_a - T(ramp.datum) > T(ramp.fill_height), near_surface, near_surface + depth);
    return simd::select(depth > T(1 - depth_factor_minimum), T(1), below_surface);
}

// What the wall force needs of the fluid (or fibre) particle a.
template <int D>
struct WallForceTarget {
    std::array<Real, D> position{};
    std::array<Real, D> velocity{};
    Real sound_speed = 0; // c_a, m/s
    Real volume = 0;      // m_a / rho_a, m^D
};

// One boundary particle (T = Real) or a batch of consecutive ones (T = simd::RealBatch).
template <int D, class T>
struct WallPoint {
    std::array<T, D> position, velocity, normal;
    std::array<std::array<T, D>, D - 1> tangent;
    std::array<T, 2 * (D - 1)> spacing; // slots as spacing_slot()
    T acting;
};

// Boundary particle k as one WallPoint (the wall loops read batches of them from packed
// rows: boundary/packed_walls.hpp).
template <int D>
WallPoint<D, Real> wall_point(const BoundaryParticles& walls, std::size_t k) {
    WallPoint<D, Real> point;
    for (int d = 0; d < D; ++d) {
        point.position[d] = walls.x[d][k];
        point.velocity[d] = walls.v[d][k];
        point.normal[d] = walls.normal[d][k];
        point.tangent[0][d] = walls.tangent1[d][k];
        if constexpr (D == 3) {
            point.tangent[1][d] = walls.tangent2[d][k];
        }
    }
    for (int s = 0; s < 2 * (D - 1); ++s) {
        point.spacing[s] = walls.spacing[s][k];
    }
    point.acting = walls.acting[k];
    return point;
}

// P(xi) of model.md section 4: the product of the tangential windows over k's tangents,
// xi = (r - psi n_k).t with the spacing on xi's side, for r = x_a - x_k and psi = r.n_k.
// Nonzero exactly within k's footprint (|xi| < D_b along each tangent).
template <int D, class T>
T tangential_factor(const std::array<T, D>& r, T psi, const WallPoint<D, T>& k) {
    T window = T(1);
    for (int j = 0; j < D - 1; ++j) {
        T xi = T(0);
        for (int d = 0; d < D; ++d) {
            xi = xi + (r[d] - psi * k.normal[d]) * k.tangent[j][d];
        }
        const T spacing = simd::select(xi > T(0), k.spacing[spacing_slot(j, true)],
                                       k.spacing[spacing_slot(j, false)]);
        window = window * tangential_window(xi, spacing);
    }
    return window;
}

template <int D>
class WallForceModel {
    static_assert(D == 2 || D == 3);

public:
    explicit WallForceModel(const WallForceParameters& p)
        : parameters_(p), beta_(p.sound_speed_coefficient / 10),
          alpha_(D == 2 ? 1 : p.particle_spacing / (std::numbers::pi * p.smoothing_length)),
          inv_support_(1 / (2 * p.smoothing_length)),
          eta2_(0.01 * p.smoothing_length * p.smoothing_length) {}

    const WallForceParameters& parameters() const { return parameters_; }
    Real alpha() const { return alpha_; } // alpha_D
    Real beta() const { return beta_; }

    // The repulsion's magnitude along n_k: alpha_D P(xi) R(psi) eps, 0 unless 0 < q < 1.
    template <class T>
    T repulsion(const WallForceTarget<D>& a, const WallPoint<D, T>& k) const {
        const auto r = relative(a.position, k.position);
        const auto dv = relative(a.velocity, k.velocity);
        const T psi = dot(r, k.normal);
        const T u_perp = dot(dv, k.normal);
        const T window = tangential_factor<D>(r, psi, k);
        const T q = psi * T(inv_support_);
        const auto in_range = psi > T(0) && q < T(1);
        const T safe_q = simd::select(in_range, q, T(0.5));
        const T amplitude =
            repulsion_amplitude(T(a.sound_speed), u_perp, beta_, parameters_.smoothing_length);
        const T eps =
            depth_factor(parameters_.depth, k.position[D - 1], T(a.position[D - 1]),
                         dot(k.velocity, k.velocity)) +
            velocity_factor(u_perp, parameters_.velocity_gain, parameters_.reference_sound_speed);
        return simd::select(in_range,
                            T(alpha_) * window * repulsion_profile(safe_q, amplitude) * eps, T(0));
    }

    // The friction's factor on (v_a - v_k): (m_a/rho_a) nu_w F r^2/(r^2 + 0.01 h^2), with
    // grad_a W_ak = F r from the kernel; 0 if psi <= 0 or beyond the support.
    template <class T, class Kernel>
    T friction(const Kernel& kernel, const WallForceTarget<D>& a, const WallPoint<D, T>& k) const {
        const auto r = relative(a.position, k.position);
        const T r2 = dot(r, r);
        const T f = kernel.gradient_factor(xsimd::sqrt(r2));
        const T factor = T(a.volume * parameters_.wall_viscosity) * f * r2 / (r2 + T(eta2_));
        return simd::select(dot(r, k.normal) > T(0), factor, T(0));
    }

    // The wall acceleration of a from k (repulsion + friction, times k's acting flag).
    // For a batch, lane l is the contribution of boundary particle first + l. With
    // nu_w = 0 (also when the implicit viscous step takes the friction) the friction's
    // kernel evaluation is skipped.
    template <class T, class Kernel>
    std::array<T, D> acceleration(const Kernel& kernel, const WallForceTarget<D>& a,
                                  const WallPoint<D, T>& k) const {
        const T push = k.acting * repulsion(a, k);
        const T drag = parameters_.wall_viscosity != 0 ? k.acting * friction(kernel, a, k) : T(0);
        std::array<T, D> result;
        for (int d = 0; d < D; ++d) {
            result[d] = push * k.normal[d] + drag * (T(a.velocity[d]) - k.velocity[d]);
        }
        return result;
    }

    // The largest distance at which a boundary particle of `walls` acts: the repulsion
    // needs psi < 2h and |xi_j| below its spacing, the friction r < 2h, so
    // r^2 < (2h)^2 + the sum of k's squared spacings bounds both. The cut-off of the wall
    // neighbour list (less its skin).
    Real reach(const BoundaryParticles& walls) const {
        Real footprint2 = 0;
        for (std::size_t k = 0; k < walls.size(); ++k) {
            Real sum = 0;
            for (int s = 0; s < 2 * (D - 1); ++s) {
                sum += walls.spacing[s][k] * walls.spacing[s][k];
            }
            footprint2 = std::max(footprint2, sum);
        }
        const Real support = 2 * parameters_.smoothing_length;
        return std::sqrt(support * support + footprint2);
    }

private:
    template <class T>
    static std::array<T, D> relative(const std::array<Real, D>& of_a,
                                     const std::array<T, D>& of_k) {
        std::array<T, D> r;
        for (int d = 0; d < D; ++d) {
            r[d] = T(of_a[d]) - of_k[d];
        }
        return r;
    }
    template <class T>
    static T dot(const std::array<T, D>& u, const std::array<T, D>& w) {
        T s = u[0] * w[0];
        for (int d = 1; d < D; ++d) {
            s = s + u[d] * w[d];
        }
        return s;
    }

    WallForceParameters parameters_;
    Real beta_, alpha_, inv_support_, eta2_;
};

} // namespace ecc
