#pragma once
// The velocity profile of a channel flow (Poiseuille, Bingham, Couette): the fluid's lattice rows
// z_j = (j + 1/2) dx, each averaged over the period, compared with an exact profile u(z).
#include <cmath>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

struct ChannelProfile {
    std::vector<Real> z;          // each row's mean height, m
    std::vector<Real> u;          // each row's mean velocity along x, m/s
    std::vector<Real> shear_rate; // each row's mean shear rate (from pass 1), 1/s
};

// Rows of thickness dx from z = 0 up to `height`; a particle belongs to the row its height
// falls in. shear_rate holds pass 1's shear rate of every fluid particle. The height is the
// last axis (2D: 1, 3D: 2), the flow along the first.
inline ChannelProfile channel_profile(const Particles& p, std::span<const Real> shear_rate, Real dx,
                                      Real height) {
    const int vertical = p.dimension() - 1;
    const int rows = static_cast<int>(std::lround(height / dx));
    std::vector<Real> z(rows, 0), u(rows, 0), gdot(rows, 0);
    std::vector<int> count(rows, 0);
    for (std::size_t a = 0; a < p.size(); ++a) {
        const int j = static_cast<int>(std::floor(p.x[vertical][a] / dx));
        if (j < 0 || j >= rows) {
            continue;
        }
        z[j] += p.x[vertical][a];
        u[j] += p.v[0][a];
        gdot[j] += shear_rate[a];
        ++count[j];
    }
    ChannelProfile profile;
    for (int j = 0; j < rows; ++j) {
        if (count[j] > 0) {
            profile.z.push_back(z[j] / count[j]);
            profile.u.push_back(u[j] / count[j]);
            profile.shear_rate.push_back(gdot[j] / count[j]);
        }
    }
    return profile;
}

// The least-squares fit u = slip + curvature z (H - z) over every fluid particle: the
// bulk viscous term sets the curvature (g_x / (2 nu) for Poiseuille flow), the wall model
// the slip.
struct ParabolaFit {
    Real slip = 0;
    Real curvature = 0;
};

inline ParabolaFit parabola_fit(const Particles& p, Real height) {
    const int vertical = p.dimension() - 1;
    Real sx = 0, sy = 0, sxx = 0, sxy = 0;
    const auto n = static_cast<Real>(p.size());
    for (std::size_t a = 0; a < p.size(); ++a) {
        const Real x = p.x[vertical][a] * (height - p.x[vertical][a]), y = p.v[0][a];
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    ParabolaFit fit;
    fit.curvature = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    fit.slip = (sy - fit.curvature * sx) / n;
    return fit;
}

// The plug half-width of a pressure- or body-force-driven channel flow: the distance from
// the centre H/2 to where the shear rate, going from the bottom plate towards the centre,
// last falls below `yield_rate`; nullopt if it never does. The shear rate is the rows'
// velocity difference |u_(j+1) - u_j| / (z_(j+1) - z_j), placed at the rows' midpoint, and
// the crossing is interpolated linearly in log(shear rate), which falls off roughly
// exponentially into the plug. On the Cross law's exact profile (the rows of H = 20 dx) this
// finds 4.88 mm for 5.00 (2.5 % low; 0.7 % at H = 40 dx); the kernel-smoothed shear rate of
// the strain-rate pass, whose support reaches into the sheared layer, would give 4.49 mm
// (10 % low) there, as large as the 10 % the plug is to be held to.
inline std::optional<Real> plug_half_width(const ChannelProfile& profile, Real height,
                                           Real yield_rate) {
    std::optional<Real> edge;
    Real previous_rate = 0, previous_z = 0;
    for (std::size_t j = 0; j + 1 < profile.z.size(); ++j) {
        const Real z = (profile.z[j] + profile.z[j + 1]) / 2;
        const Real rate =
            std::abs(profile.u[j + 1] - profile.u[j]) / (profile.z[j + 1] - profile.z[j]);
        if (j > 0 && z <= height / 2 && previous_rate >= yield_rate && rate < yield_rate) {
            const Real t =
                rate > 0 ? std::log(previous_rate / yield_rate) / std::log(previous_rate / rate)
                         : 1;
            edge = previous_z + (z - previous_z) * t;
        }
        previous_rate = rate;
        previous_z = z;
    }
    if (!edge) {
        return std::nullopt;
    }
    return height / 2 - *edge;
}

// || u - u_exact ||_2 / || u_exact ||_2 over the rows.
inline Real relative_l2_error(const ChannelProfile& profile,
                              const std::function<Real(Real)>& exact) {
    Real error = 0, norm = 0;
    for (std::size_t j = 0; j < profile.z.size(); ++j) {
        const Real e = exact(profile.z[j]);
        error += (profile.u[j] - e) * (profile.u[j] - e);
        norm += e * e;
    }
    return norm > 0 ? std::sqrt(error / norm) : std::sqrt(error);
}

} // namespace ecc
