#pragma once
// The settled pressure of a liquid column at rest against rho0 g (H - z): particles are
// binned in horizontal layers of one spacing, and each layer's mean pressure is compared
// with the hydrostatic pressure at the layer's height. H is measured, not assumed: the
// mean height of each lattice column's top particle, plus half a spacing. The lattice may
// sit at any offset from z = 0 (repulsive walls: rows at whole spacings; dummy walls: at
// half spacings): the rows' offset is the particles' mean phase along z (a circular mean
// of z / dx), and a layer is the particles nearest one row, at that row's height.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "core/real.hpp"
#include "particles/particles.hpp"

namespace ecc {

struct PressureLayer {
    Real z;        // the layer's height, m
    Real mean;     // its particles' mean pressure, Pa
    Real expected; // rho0 g (H - z), Pa
    Real relative_error() const { return std::abs(mean - expected) / expected; }
};

// The layers more than `skip_layers` spacings below the surface (at the surface the
// relative error of a near-zero pressure means nothing).
template <int D>
std::vector<PressureLayer> hydrostatic_layers(const Particles& p, Real dx, Real rho_g,
                                              int skip_layers = 3) {
    std::array<Real, D> offset; // the lattice's offset on each axis, from the mean phase
    for (int d = 0; d < D; ++d) {
        Real s = 0, c = 0;
        for (std::size_t a = 0; a < p.size(); ++a) {
            s += std::sin(2 * std::numbers::pi * p.x[d][a] / dx);
            c += std::cos(2 * std::numbers::pi * p.x[d][a] / dx);
        }
        offset[d] = std::atan2(s, c) / (2 * std::numbers::pi) * dx;
    }
    auto row = [&](int d, Real x) { return std::lround((x - offset[d]) / dx); };
    std::map<long, Real> column_top;
    std::map<long, std::pair<Real, int>> layer;
    for (std::size_t a = 0; a < p.size(); ++a) {
        long column = 0;
        for (int d = 0; d < D - 1; ++d) {
            column = column * 100000 + row(d, p.x[d][a]);
        }
        auto [top, fresh] = column_top.try_emplace(column, p.x[D - 1][a]);
        if (!fresh) {
            top->second = std::max(top->second, p.x[D - 1][a]);
        }
        auto& bin = layer[row(D - 1, p.x[D - 1][a])];
        bin.first += p.p[a];
        bin.second += 1;
    }
    Real surface = 0;
    for (const auto& [column, top] : column_top) {
        surface += top;
    }
    surface = surface / static_cast<Real>(column_top.size()) + 0.5 * dx;
    std::vector<PressureLayer> layers;
    for (const auto& [bin, sum] : layer) {
        const Real z = offset[D - 1] + static_cast<Real>(bin) * dx;
        if (surface - z >= (skip_layers + 0.5) * dx * (1 - 1e-9)) {
            layers.push_back({z, sum.first / sum.second, rho_g * (surface - z)});
        }
    }
    return layers;
}

} // namespace ecc
