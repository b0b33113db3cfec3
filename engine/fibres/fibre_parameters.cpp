#include "fibres/fibre_parameters.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ecc {

FibreDefaults default_fibre_parameters(int dimension) {
    FibreDefaults d;
    d.max_inclination_deg = dimension == 2 ? 30 : 90;
    return d;
}

void add_fibre_parameters(ParameterSchema& s, const FibreDefaults& d) {
    s.integer("fibre_particles", d.particles, "particles per fibre n_p", 2, 1000)
        .real("fibre_length", d.length, "m", "fibre length L_f", 1e-5, 1.0)
        .real("fibre_diameter", d.diameter, "m", "fibre diameter d_f", 1e-7, 1e-2)
        .real("fibre_modulus", d.modulus, "Pa", "fibre Young modulus E_f (fresh-state model)", 1e3,
              1e13)
        .real("fibre_volume_fraction", d.volume_fraction, "",
              "V_f: fibre count = round(V_f x mortar particles) unless fibre_count is given", 0.0,
              0.5)
        .integer("fibre_count", d.count, "number of fibres (-1: from fibre_volume_fraction)", -1,
                 1e8)
        .real("fibre_max_inclination", d.max_inclination_deg, "deg",
              "psi_max, in degrees: inclination from the horizontal uniform in [0, psi_max] (3D) "
              "or [-psi_max, psi_max] (2D)",
              0.0, 90.0)
        .real("fibre_min_distance_over_dx", d.min_distance_over_dx, "",
              "d_min / dx: least distance of a new fibre particle to any mortar or fibre particle",
              0.0, 1.0)
        .choice("fibre_mass", d.mass, {"mortar", "own_volume", "displaced_mortar"},
                "fibre particle mass: rho0 x its share of the fibre volume, a mortar particle's "
                "(added to the fill, model.md), or a mortar particle's in place of the nearest "
                "one")
        .integer("fibre_max_tries", d.max_tries, "draws allowed for one fibre before giving up", 1,
                 1e9)
        .real("fibre_link_dt_coefficient", d.link_dt_coefficient, "",
              "C of the fibre-link time-step limit C sqrt(m r0_f / EA)", 1e-4, 1.0);
}

Real FibreParameters::axial_stiffness() const {
    return modulus * std::numbers::pi * diameter * diameter / 4;
}

std::size_t FibreParameters::fibre_count(std::size_t mortar_particles) const {
    if (count >= 0) {
        return static_cast<std::size_t>(count);
    }
    return static_cast<std::size_t>(
        std::llround(volume_fraction * static_cast<Real>(mortar_particles)));
}

Real FibreParameters::fibre_particle_volume(int dimension) const {
    const Real share = length / static_cast<Real>(particles_per_fibre);
    return dimension == 2 ? diameter * share : std::numbers::pi * diameter * diameter / 4 * share;
}

FibreParameters read_fibre_parameters(const Config& c) {
    FibreParameters f;
    f.particles_per_fibre = static_cast<int>(c.integer("fibre_particles"));
    f.length = c.real("fibre_length");
    f.diameter = c.real("fibre_diameter");
    f.modulus = c.real("fibre_modulus");
    f.volume_fraction = c.real("fibre_volume_fraction");
    f.count = c.integer("fibre_count");
    f.max_inclination = c.real("fibre_max_inclination") * std::numbers::pi / 180;
    f.min_distance_over_dx = c.real("fibre_min_distance_over_dx");
    const std::string& mass = c.text("fibre_mass");
    if (mass == "mortar") {
        f.mass = FibreMass::mortar;
    } else if (mass == "own_volume") {
        f.mass = FibreMass::own_volume;
    } else if (mass == "displaced_mortar") {
        f.mass = FibreMass::displaced_mortar;
    } else {
        throw std::logic_error("unhandled fibre_mass " + mass); // the schema admits only these
    }
    f.max_tries = c.integer("fibre_max_tries");
    f.link_dt_coefficient = c.real("fibre_link_dt_coefficient");
    return f;
}

} // namespace ecc
