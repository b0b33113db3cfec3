#include "io/particle_snapshot.hpp"

#include <algorithm>
#include <map>

namespace ecc {

namespace {

// Orders the links of one fibre into a chain of particles; empty if they are not one
// simple open chain.
std::vector<ParticleIndex> chain_of(std::span<const FibreLink> links) {
    std::map<ParticleIndex, std::vector<ParticleIndex>> neighbours;
    for (const FibreLink& l : links) {
        neighbours[l.i].push_back(l.j);
        neighbours[l.j].push_back(l.i);
    }
    const bool at_most_two = std::all_of(neighbours.begin(), neighbours.end(),
                                         [](const auto& n) { return n.second.size() <= 2; });
    const auto end = std::find_if(neighbours.begin(), neighbours.end(),
                                  [](const auto& n) { return n.second.size() == 1; });
    if (!at_most_two || end == neighbours.end()) {
        return {};
    }
    // From one end of a path to the other; the walk covers every particle only if the
    // links are one connected chain.
    std::vector<ParticleIndex> chain{end->first, end->second.front()};
    while (neighbours[chain.back()].size() == 2) {
        const auto& next = neighbours[chain.back()];
        const ParticleIndex previous = chain[chain.size() - 2];
        chain.push_back(next[0] == previous ? next[1] : next[0]);
    }
    if (chain.size() != neighbours.size()) {
        return {};
    }
    return chain;
}

} // namespace

std::vector<std::vector<ParticleIndex>> fibre_polylines(const Particles& particles) {
    std::map<std::int32_t, std::vector<FibreLink>> links_by_fibre;
    for (const FibreLink& l : particles.links.all()) {
        links_by_fibre[particles.fibre_id[l.i]].push_back(l);
    }
    std::vector<std::vector<ParticleIndex>> polylines;
    for (const auto& [fibre, links] : links_by_fibre) {
        std::vector<ParticleIndex> chain = chain_of(links);
        if (!chain.empty()) {
            polylines.push_back(std::move(chain));
            continue;
        }
        for (const FibreLink& l : links) {
            polylines.push_back({l.i, l.j});
        }
    }
    return polylines;
}

VtuSnapshot make_particle_snapshot(const Particles& particles,
                                   const std::vector<NamedRealField>& extra) {
    const bool three_d = particles.dimension() == 3;
    const std::span<const Real> no_z;
    VtuSnapshot snapshot;
    snapshot.set_points(particles.x[0], particles.x[1], three_d ? particles.x[2] : no_z);

    std::vector<std::uint8_t> type(particles.size());
    std::transform(particles.kind.begin(), particles.kind.end(), type.begin(),
                   [](Kind k) { return static_cast<std::uint8_t>(k); });
    snapshot.add_scalar("type", std::span<const std::uint8_t>(type));
    snapshot.add_vector("velocity", particles.v[0], particles.v[1],
                        three_d ? particles.v[2] : no_z);
    snapshot.add_scalar("pressure", std::span<const Real>(particles.p));
    snapshot.add_scalar("density", std::span<const Real>(particles.rho));
    snapshot.add_scalar("fibre_id", std::span<const std::int32_t>(particles.fibre_id));
    for (const NamedRealField& field : extra) {
        snapshot.add_scalar(field.name, field.values);
    }
    for (const auto& polyline : fibre_polylines(particles)) {
        snapshot.add_polyline(polyline);
    }
    return snapshot;
}

void write_particle_snapshot(const std::filesystem::path& path, const Particles& particles,
                             const std::vector<NamedRealField>& extra) {
    make_particle_snapshot(particles, extra).write(path);
}

} // namespace ecc
