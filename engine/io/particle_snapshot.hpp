#pragma once
// One .vtu snapshot of the particles: position, type (Kind as UInt8), velocity, pressure,
// density, fibre_id, plus any extra Real fields named by the caller (e.g. mu_eff). Each
// fibre is drawn as one polyline following its links.
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "core/real.hpp"
#include "io/vtu_writer.hpp"
#include "particles/particles.hpp"

namespace ecc {

struct NamedRealField {
    std::string_view name;
    std::span<const Real> values; // one per particle
};

// The particle chain of each fibre, in link order. A fibre whose links do not form one
// simple chain gives one 2-point polyline per link instead.
std::vector<std::vector<ParticleIndex>> fibre_polylines(const Particles& particles);

VtuSnapshot make_particle_snapshot(const Particles& particles,
                                   const std::vector<NamedRealField>& extra = {});

// Atomic; throws OutputError naming the path.
void write_particle_snapshot(const std::filesystem::path& path, const Particles& particles,
                             const std::vector<NamedRealField>& extra = {});

} // namespace ecc
