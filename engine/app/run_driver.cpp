#include "app/run_driver.hpp"

#include <chrono>
#include <ctime>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include "app/case_registry.hpp"
#include "config/config.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/run_summary.hpp"

namespace ecc {

namespace {

const CaseDefinition& find_case(const std::string& name) {
    const auto& registry = CaseRegistry::instance();
    if (const PlannedCase* planned = registry.find_planned(name)) {
        throw InputError(fmt::format("--case {}: not yet built ({}; waits for: {})", name,
                                     planned->description, planned->waits_for));
    }
    const CaseDefinition* definition = registry.find(name);
    if (definition == nullptr) {
        throw InputError(
            fmt::format("--case {}: unknown case (ecc_engine --list-cases lists them)", name));
    }
    return *definition;
}

std::string resolve_case_name(const RunRequest& request) {
    if (!request.case_name.empty()) {
        return request.case_name;
    }
    auto name = Config::case_name_in_file(*request.config_file);
    if (!name) {
        throw InputError(fmt::format("{}: key 'case' is missing (name the case in the file or "
                                     "give --case)",
                                     request.config_file->string()));
    }
    return *name;
}

Config resolve_config(const RunRequest& request, const std::string& name,
                      const CaseDefinition& definition) {
    Config config(name, definition.parameters());
    if (request.config_file) {
        config.apply_file(*request.config_file);
    }
    for (const auto& assignment : request.assignments) {
        config.apply_assignment(assignment);
    }
    if (request.seed) {
        if (config.schema().find("seed") == nullptr) {
            throw InputError(fmt::format("--seed: case '{}' has no random input", name));
        }
        config.apply_assignment(fmt::format("seed={}", *request.seed));
    }
    return config;
}

// Removes what a run that failed on bad input wrote, so that bad input leaves nothing.
void remove_partial_output(const std::filesystem::path& dir, bool created_here) {
    std::error_code ec;
    std::filesystem::remove(dir / "config.toml", ec);
    if (created_here && std::filesystem::is_empty(dir, ec)) {
        std::filesystem::remove(dir, ec);
    }
}

} // namespace

std::filesystem::path default_run_directory(const std::string& case_name) {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
    std::filesystem::path dir =
        std::filesystem::path("runs") / fmt::format("{}-{}", case_name, stamp);
    for (int k = 2; std::filesystem::exists(dir); ++k) { // two runs in one second
        dir = std::filesystem::path("runs") / fmt::format("{}-{}-{}", case_name, stamp, k);
    }
    return dir;
}

int run_case(const RunRequest& request) {
    const std::string name = resolve_case_name(request);
    const CaseDefinition& definition = find_case(name);
    const Config config = resolve_config(request, name, definition);
    if (request.print_config_only) {
        fmt::print("{}", config.to_toml());
        return 0;
    }

    const std::filesystem::path out = request.out_dir.value_or(default_run_directory(name));
    const bool created_here = !std::filesystem::exists(out);
    create_output_directory(out);
    write_file_atomically(out / "config.toml", config.to_toml());

    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(request.threads));
    RunSummary summary;
    summary.case_name = name;
    summary.threads = request.threads;
    RunContext context{config, out, request.threads, summary};

    spdlog::info("case {}: running into {}", name, out.string());
    const auto start = std::chrono::steady_clock::now();
    try {
        definition.run(context);
    } catch (const InputError&) {
        remove_partial_output(out, created_here);
        throw;
    }
    summary.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double sph_particles =
        static_cast<double>(summary.particles.mortar + summary.particles.fibre);
    summary.particle_steps_per_s =
        summary.wall_time_s > 0
            ? sph_particles * static_cast<double>(summary.steps) / summary.wall_time_s
            : 0.0;
    summary.write(out / "summary.json");
    spdlog::info("case {}: {} in {:.3f} s; summary {}", name, summary.status, summary.wall_time_s,
                 (out / "summary.json").string());
    return summary.status == "ok" ? 0 : exit_unstable;
}

} // namespace ecc
