#pragma once
// The fibre keys of a flow case (model.md sections 5 and 6, cases.md): the fibre itself
// (particles per fibre, length, diameter, modulus), how many fibres the fill gets, how they
// are drawn (inclination range, minimum distance, bounded rejection sampling), the fibre
// particle mass and the fibre-link time-step coefficient. Every fibre case declares them
// through add_fibre_parameters() and reads them once with read_fibre_parameters().
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/config.hpp"
#include "config/parameter_schema.hpp"
#include "core/real.hpp"

namespace ecc {

// fibre_mass: `own_volume` (the default) gives a fibre particle rho0 times its share of the
// fibre's volume (fibre_particle_volume()), so the fill holds the test's volume of material
// (issue 37 item 2; perf/validation/fibre-fill/); `mortar` gives it the mass of a mortar
// particle at its height (rho(z) dx^D, as the lattice fill does; model.md section 5), added
// to the fill (14 % more material at V_f = 2 % and 7 particles a fibre); `displaced_mortar`
// gives it a mortar particle's mass and removes the mortar particle nearest to it
// (fibres/mortar_displacement.hpp).
enum class FibreMass { mortar, own_volume, displaced_mortar };

// Defaults a case may change before the keys are declared (2D cases fix their count).
struct FibreDefaults {
    std::int64_t particles = 7;
    Real length = 0.012;           // L_f [m]
    Real diameter = 39e-6;         // d_f [m]
    Real modulus = 42.8e9;         // E_f [Pa], the fresh-state value (model.md section 1)
    Real volume_fraction = 0.02;   // V_f
    std::int64_t count = -1;       // -1: round(V_f x mortar particles)
    Real max_inclination_deg = 90; // psi_max [deg]
    Real min_distance_over_dx = 0.25;
    std::string mass = "own_volume";
    std::int64_t max_tries = 10000;
    Real link_dt_coefficient = 0.2;
};

// psi_max = 90 deg in 3D, 30 deg in 2D (model.md section 5).
FibreDefaults default_fibre_parameters(int dimension);

// Declares the keys: fibre_particles, fibre_length, fibre_diameter, fibre_modulus,
// fibre_volume_fraction, fibre_count, fibre_max_inclination (degrees),
// fibre_min_distance_over_dx, fibre_mass, fibre_max_tries, fibre_link_dt_coefficient.
void add_fibre_parameters(ParameterSchema& schema, const FibreDefaults& defaults);

struct FibreParameters {
    int particles_per_fibre = 7; // n_p
    Real length = 0.012;         // L_f [m]
    Real diameter = 39e-6;       // d_f [m]
    Real modulus = 42.8e9;       // E_f [Pa]
    Real volume_fraction = 0.02; // V_f
    std::int64_t count = -1;     // the fibre count, or -1 for round(V_f x mortar particles)
    Real max_inclination = 1.5707963267948966; // psi_max [rad] (the key is in degrees)
    Real min_distance_over_dx = 0.25;          // d_min / dx
    FibreMass mass = FibreMass::own_volume;
    std::int64_t max_tries = 10000; // draws allowed for one fibre before giving up
    Real link_dt_coefficient = 0.2; // the 0.2 of 0.2 sqrt(m r0_f / EA) (model.md section 6)

    // r0_f = L_f / (n_p - 1) [m].
    Real rest_length() const { return length / static_cast<Real>(particles_per_fibre - 1); }
    // EA = E_f pi d_f^2 / 4 [N] (model.md section 5).
    Real axial_stiffness() const;
    // d_min [m] at the mortar spacing dx.
    Real min_distance(Real dx) const { return min_distance_over_dx * dx; }
    // The number of fibres for a fill of `mortar_particles`: fibre_count when given, else
    // round(V_f x mortar particles) (cases.md).
    std::size_t fibre_count(std::size_t mortar_particles) const;
    // The key the fibre count came from (for error messages): fibre_count or
    // fibre_volume_fraction.
    const char* count_key() const { return count >= 0 ? "fibre_count" : "fibre_volume_fraction"; }
    // One particle's share of the fibre, L_f / n_p long: pi d_f^2 / 4 x L_f / n_p [m^3] in
    // 3D; in 2D (masses per unit depth, like rho dx^2) its area in the plane,
    // d_f x L_f / n_p [m^2].
    Real fibre_particle_volume(int dimension) const;
};

FibreParameters read_fibre_parameters(const Config& config);

} // namespace ecc
