#pragma once
// RunSummary: the JSON record of one run (summary.json). Its key names are a public
// interface read by scripts: "case", "dimension", "particles" {"mortar", "fibre",
// "boundary", "fibres"}, "dx", "h", "steps", "simulated_time_s", "wall_time_s",
// "threads", "particle_steps_per_s", "status", "indices", "notes" (index name -> why it was not
// measured; such an index is null in "indices"), plus "engine_version" and, for runs that step,
// "phases" {name: {"seconds", "share"}} (share of the timed phases' sum).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/phase_times.hpp"
#include "particles/particles.hpp"

namespace ecc {

struct ParticleCounts {
    std::uint64_t mortar = 0;
    std::uint64_t fibre = 0; // fibre particles
    std::uint64_t boundary = 0;
    std::uint64_t fibres = 0; // distinct fibres
};

ParticleCounts count_particles(const Particles& particles);

struct RunSummary {
    std::string case_name; // key "case"
    int dimension = 0;
    ParticleCounts particles;
    double dx = 0; // m
    double h = 0;  // m
    std::uint64_t steps = 0;
    double simulated_time_s = 0;
    double wall_time_s = 0;
    int threads = 0;
    double particle_steps_per_s = 0;
    std::string status = "ok";                // "ok", "stopped: <reason>", "interrupted"
    std::map<std::string, double> indices;    // the case's results, by name
    std::map<std::string, std::string> notes; // index name -> why it was not measured
    PhaseTimes phases;                        // wall time per phase (flow cases)

    // Records `index` as not measured (null in "indices"), with the reason.
    void not_measured(const std::string& index, std::string reason);

    // Keys in the order above. A non-finite number is written as null.
    nlohmann::ordered_json to_json() const;
    // Atomic, 2-space indent; throws OutputError naming the path.
    void write(const std::filesystem::path& path) const;
};

} // namespace ecc
