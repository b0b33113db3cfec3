#pragma once
// The settled pressure of a liquid column at rest against rho0 g (H - z): particles are
// binned in horizontal layers of one spacing, and each layer's mean pressure is compared
// with the hydrostatic pressure at the layer's height (its particles' mean height). H is
// measured, not assumed: the mean height of each lattice column's top particle, plus half a
// spacing. Layers and columns are counted from the lowest particle, so the lattice may sit
// at any offset (repulsive walls: one spacing from the wall; dummy walls: half a spacing).
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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
    struct Bin {
        Real pressure = 0;
        Real z = 0;
        int count = 0;
    };
    std::array<Real, D> lowest;
    lowest.fill(INFINITY);
    for (std::size_t a = 0; a < p.size(); ++a) {
        for (int d = 0; d < D; ++d) {
            lowest[d] = std::min(lowest[d], p.x[d][a]);
        }
    }
    std::map<long, Real> column_top;
    std::map<long, Bin> layer;
    for (std::size_t a = 0; a < p.size(); ++a) {
        long column = 0;
        for (int d = 0; d < D - 1; ++d) {
            column = column * 100000 + std::lround((p.x[d][a] - lowest[d]) / dx);
        }
        auto [top, fresh] = column_top.try_emplace(column, p.x[D - 1][a]);
        if (!fresh) {
            top->second = std::max(top->second, p.x[D - 1][a]);
        }
        Bin& bin = layer[std::lround((p.x[D - 1][a] - lowest[D - 1]) / dx)];
        bin.pressure += p.p[a];
        bin.z += p.x[D - 1][a];
        bin.count += 1;
    }
    Real surface = 0;
    for (const auto& [column, top] : column_top) {
        surface += top;
    }
    surface = surface / static_cast<Real>(column_top.size()) + 0.5 * dx;
    std::vector<PressureLayer> layers;
    for (const auto& [index, bin] : layer) {
        const Real z = bin.z / bin.count;
        // (a quarter spacing of margin: a settled layer is not exactly on its lattice row)
        if (surface - z >= (skip_layers + 0.25) * dx) {
            layers.push_back({z, bin.pressure / bin.count, rho_g * (surface - z)});
        }
    }
    return layers;
}

} // namespace ecc
