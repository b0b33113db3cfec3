#include "bridging/material.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace ecc::bridging {

namespace {

struct TableRow {
    double volume_fraction;
    Interface interface;
};

// bridging.md section 2: tau_0 (MPa), G_d (J/m^2), f, beta by V_f.
constexpr std::array<TableRow, 3> interface_table{{
    {0.001, {1.91e6, 1.24, 0.20, 0.63}},
    {0.005, {1.58e6, 1.13, 0.20, 0.60}},
    {0.020, {1.31e6, 1.08, 0.20, 0.58}},
}};

} // namespace

std::optional<Interface> tabulated_interface(double volume_fraction) {
    for (const TableRow& row : interface_table) {
        if (std::abs(volume_fraction - row.volume_fraction) <= 1e-9) {
            return row.interface;
        }
    }
    return std::nullopt;
}

Material yang2008_material(double volume_fraction) {
    const std::optional<Interface> interface = tabulated_interface(volume_fraction);
    if (!interface) {
        throw InputError(
            fmt::format("fibre volume fraction {} has no tabulated interface (0.001, 0.005, 0.02)",
                        volume_fraction));
    }
    Material material;
    material.interface = *interface;
    material.volume_fraction = volume_fraction;
    return material;
}

} // namespace ecc::bridging
