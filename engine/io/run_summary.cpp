#include "io/run_summary.hpp"

#include <set>

#include "io/atomic_file.hpp"

namespace ecc {

ParticleCounts count_particles(const Particles& particles) {
    ParticleCounts counts;
    std::set<std::int32_t> fibres;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        switch (particles.kind[i]) {
        case Kind::mortar:
            ++counts.mortar;
            break;
        case Kind::fibre:
            ++counts.fibre;
            break;
        case Kind::boundary:
            ++counts.boundary;
            break;
        }
        if (particles.fibre_id[i] != no_fibre) {
            fibres.insert(particles.fibre_id[i]);
        }
    }
    counts.fibres = fibres.size();
    return counts;
}

void RunSummary::not_measured(const std::string& index, std::string reason) {
    indices.erase(index);
    notes[index] = std::move(reason);
}

nlohmann::ordered_json RunSummary::to_json() const {
    nlohmann::ordered_json j;
    j["case"] = case_name;
    j["engine_version"] = ECC_VERSION;
    j["dimension"] = dimension;
    j["particles"] = {{"mortar", particles.mortar},
                      {"fibre", particles.fibre},
                      {"boundary", particles.boundary},
                      {"fibres", particles.fibres}};
    j["dx"] = dx;
    j["h"] = h;
    j["steps"] = steps;
    j["simulated_time_s"] = simulated_time_s;
    j["wall_time_s"] = wall_time_s;
    j["threads"] = threads;
    j["particle_steps_per_s"] = particle_steps_per_s;
    j["status"] = status;
    j["indices"] = nlohmann::ordered_json::object();
    for (const auto& [name, value] : indices) {
        j["indices"][name] = value;
    }
    j["notes"] = nlohmann::ordered_json::object();
    for (const auto& [name, reason] : notes) {
        j["indices"][name] = nullptr;
        j["notes"][name] = reason;
    }
    if (const double timed = phases.total(); timed > 0) {
        j["phases"] = nlohmann::ordered_json::object();
        for (std::size_t k = 0; k < phase_count; ++k) {
            const auto phase = static_cast<Phase>(k);
            j["phases"][std::string(to_string(phase))] = {{"seconds", phases.seconds(phase)},
                                                          {"share", phases.seconds(phase) / timed}};
        }
    }
    return j;
}

void RunSummary::write(const std::filesystem::path& path) const {
    write_file_atomically(path, to_json().dump(2) + "\n");
}

} // namespace ecc
