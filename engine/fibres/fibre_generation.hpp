#pragma once
// Fibre generation (model.md section 5): straight fibres of n_p particles r0_f apart, the
// centre uniform in the fill region, the direction with azimuth uniform in [0, 2 pi) and
// inclination from the horizontal uniform in [0, psi_max] (3D), or (cos psi, sin psi) with
// psi uniform in [-psi_max, psi_max] (2D); the vertical axis is the last one. A drawn fibre
// is rejected and redrawn if its centre or one of its particles lies outside the fill
// region, or one of its particles is closer than d_min to a mortar particle or to another
// fibre's particle; each fibre gets at most fibre_max_tries draws.
//
// Reproducible bit for bit: one std::mt19937_64 seeded with the case seed, uniforms made
// from its output by an exact conversion (unit_uniform), and a serial generation, so the
// fibres depend only on the seed, the parameters and the particles already present.
#include <array>
#include <cstdint>
#include <functional>
#include <random>

#include "core/real.hpp"
#include "fibres/fibre_parameters.hpp"
#include "particles/particles.hpp"

namespace ecc {

// A uniform double in [0, 1) from the top 53 bits of one draw: exact, and the same on every
// standard library (std::uniform_real_distribution is not specified bit for bit).
inline Real unit_uniform(std::mt19937_64& random) {
    return static_cast<Real>(random() >> 11) * 0x1.0p-53;
}

// Where fibres may lie: an axis-aligned box, and within it the points where `inside` is
// true (all of the box when `inside` is empty).
template <int D>
struct FibreFillRegion {
    using Point = std::array<Real, D>;
    Point lower{};
    Point upper{};
    std::function<bool(const Point&)> inside;

    bool contains(const Point& x) const {
        for (int d = 0; d < D; ++d) {
            if (!(x[d] >= lower[d] && x[d] <= upper[d])) {
                return false;
            }
        }
        return !inside || inside(x);
    }
};

template <int D>
struct FibreFill {
    FibreFillRegion<D> region;
    Real dx = 0;                // the mortar spacing [m]: d_min, and the mortar mass rho dx^D
    Real reference_density = 0; // rho0 [kg/m^3], for fibre_mass = own_volume
    // The density the mortar has at height z = x[D-1] (its hydrostatic initial density).
    std::function<Real(Real)> density;
    std::uint64_t seed = 0;
};

struct GeneratedFibres {
    std::size_t fibres = 0;
    // The new particles are [first_particle, first_particle + fibres n_p), fibre after fibre,
    // each in chain order; fibre k has fibre id first_fibre_id + k.
    ParticleIndex first_particle = 0;
    std::int32_t first_fibre_id = 0;
    std::uint64_t draws = 0; // fibres drawn, accepted or rejected
};

// Adds parameters.fibre_count(mortar particles present) fibres to `particles` (Kind::fibre,
// density fill.density(z), mass per fibre_mass) and their links (i, i+1, r0_f). Fibre ids
// continue after the largest one present. Throws InputError (one line naming fibre_count or
// fibre_volume_fraction) when a fibre finds no place in fibre_max_tries draws, and
// std::invalid_argument for an empty region box, dx <= 0 or no density function.
template <int D>
GeneratedFibres add_fibres(Particles& particles, const FibreParameters& parameters,
                           const FibreFill<D>& fill);

} // namespace ecc
