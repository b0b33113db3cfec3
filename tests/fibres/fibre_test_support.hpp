#pragma once
// Shared set-ups of the fibre tests: a mortar lattice in a box with its hydrostatic
// density, and the fibre fill of the same box.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "fibres/fibre_generation.hpp"
#include "fibres/fibre_parameters.hpp"
#include "particles/particles.hpp"
#include "scene/lattice_fill.hpp"
#include "sph/equation_of_state.hpp"

namespace ecc::testing {

inline constexpr Real test_rho0 = 2065;
inline constexpr Real test_gravity = 9.81;

// A mortar lattice of spacing dx filling [0, upper], hydrostatic from the top.
template <int D>
struct MortarBox {
    std::array<Real, D> upper;
    Real dx;
    TaitEquationOfState eos;
    Particles particles{D};

    MortarBox(const std::array<Real, D>& box_upper, Real spacing)
        : upper(box_upper), dx(spacing), eos(TaitEquationOfState::from_fill_height(
                                             test_rho0, 10, test_gravity, box_upper[D - 1])) {
        std::array<Real, D> lower{};
        add_lattice_fill<D>(particles, lower, upper, dx, upper[D - 1], eos, test_gravity);
    }

    Real density(Real z) const { return eos.hydrostatic_density(upper[D - 1] - z, test_gravity); }

    // The fibre fill of the whole box, with the mortar's density.
    FibreFill<D> fill(std::uint64_t seed) const {
        FibreFill<D> f;
        f.region.upper = upper;
        f.dx = dx;
        f.reference_density = test_rho0;
        f.density = [this](Real z) { return density(z); };
        f.seed = seed;
        return f;
    }
};

// The fibre keys of a case of that dimension with their defaults, then `assignments`
// ("key=value") applied, read as a case reads them.
inline FibreParameters fibre_parameters(int dimension,
                                        std::initializer_list<std::string_view> assignments = {}) {
    ParameterSchema schema;
    add_fibre_parameters(schema, default_fibre_parameters(dimension));
    Config config("fibre-test", schema);
    for (const std::string_view a : assignments) {
        config.apply_assignment(a);
    }
    return read_fibre_parameters(config);
}

} // namespace ecc::testing
