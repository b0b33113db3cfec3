#include "app/run_driver.hpp"

#include <chrono>
#include <ctime>
#include <new>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include "app/case_registry.hpp"
#include "app/output_directory.hpp"
#include "app/scene_size.hpp"
#include "config/config.hpp"
#include "core/error.hpp"
#include "core/machine_memory.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/plots.hpp"
#include "io/run_summary.hpp"
#include "run/interruption.hpp"

namespace ecc {

namespace {

// `origin`: where the name was given, for the message ("--case", or the file's key).
const CaseDefinition& find_case(const std::string& name, const std::string& origin) {
    const auto& registry = CaseRegistry::instance();
    const CaseDefinition* definition = registry.find(name);
    if (definition == nullptr) {
        throw InputError(
            fmt::format("{} {}: unknown case (ecc_engine --list-cases lists them)", origin, name));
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

std::string case_name_origin(const RunRequest& request) {
    return request.case_name.empty()
               ? fmt::format("{}: key 'case' =", request.config_file->string())
               : std::string("--case");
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
        try {
            config.apply_assignment(fmt::format("seed={}", *request.seed));
        } catch (const InputError& e) { // named as the user gave it
            std::string message = e.what();
            const std::string given = fmt::format("--set seed={}", *request.seed);
            if (message.starts_with(given)) {
                message.replace(0, given.size(), fmt::format("--seed {}", *request.seed));
            }
            throw InputError(message);
        }
    }
    return config;
}

// Removes what a run that failed on bad input after opening its output wrote (its
// config.toml, and the directory if this run created it and it is empty again).
void remove_partial_output(const std::filesystem::path& dir, bool created_here) {
    std::error_code ec;
    std::filesystem::remove(dir / "config.toml", ec);
    if (created_here && std::filesystem::is_empty(dir, ec)) {
        std::filesystem::remove(dir, ec);
    }
}

// A scene too large for the allocator, caught before anything was written: bad input.
InputError out_of_memory(const Config& config) {
    const std::string machine = format_bytes(physical_memory_bytes());
    if (config.schema().find("dx") != nullptr) {
        return InputError(fmt::format("dx = {}: the scene does not fit in this machine's memory "
                                      "({}); raise dx",
                                      config.real("dx"), machine));
    }
    return InputError(fmt::format("case '{}': the scene does not fit in this machine's memory ({})",
                                  config.case_name(), machine));
}

// --restart RUN_DIR: the run's own config.toml, into the run's directory.
RunRequest restart_request(const RunRequest& request) {
    const std::filesystem::path& dir = *request.restart_dir;
    RunRequest continued = request;
    continued.config_file = dir / "config.toml";
    continued.out_dir = dir;
    for (const auto& file : {*continued.config_file, dir / checkpoint_file_name}) {
        if (!std::filesystem::is_regular_file(file)) {
            throw InputError(fmt::format("--restart {}: no {} there (not a run directory, or a "
                                         "run that never wrote a checkpoint)",
                                         dir.string(), file.filename().string()));
        }
    }
    return continued;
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

void check_run(RunRequest request) {
    request.check_only = true;
    const auto level = spdlog::get_level();
    spdlog::set_level(spdlog::level::warn); // not the "checked" line of every point
    try {
        run_case(request);
    } catch (...) {
        spdlog::set_level(level);
        throw;
    }
    spdlog::set_level(level);
}

int run_case(const RunRequest& original) {
    const bool restart = original.restart_dir.has_value();
    const RunRequest request = restart ? restart_request(original) : original;
    const std::string name = resolve_case_name(request);
    const CaseDefinition& definition = find_case(name, case_name_origin(request));
    const Config config = resolve_config(request, name, definition);
    if (request.print_config_only) {
        fmt::print("{}", config.to_toml());
        return 0;
    }

    const std::filesystem::path out = request.out_dir.value_or(default_run_directory(name));
    if (!restart) { // with --check too: the run it checks would be refused
        check_output_directory(out, request.overwrite);
    }

    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(request.threads));
    RunSummary summary;
    summary.case_name = name;
    summary.threads = request.threads;
    check_scene_size(definition, config, request.threads);
    RunContext context{config, out, request.threads, summary};
    context.restart = restart;
    context.check_only = request.check_only;
    bool opened = false, created_here = false;
    context.open_output = [&] { // once the scene is checked (solver/scene_check.hpp)
        created_here = !std::filesystem::exists(out);
        if (request.overwrite) {
            clear_run_files(out);
        }
        create_output_directory(out);
        if (!restart) { // a restart continues with the config.toml it read
            write_file_atomically(out / "config.toml", config.to_toml());
        }
        opened = true;
    };
    clear_interruption();
    const InterruptionHandlers interruption_handlers;

    const auto start = std::chrono::steady_clock::now();
    try {
        definition.run(context);
    } catch (const std::bad_alloc&) {
        if (opened) {
            throw;
        }
        throw out_of_memory(config);
    } catch (const InputError&) {
        if (opened && !restart) { // a refused restart leaves the run directory as it was
            remove_partial_output(out, created_here);
        }
        throw;
    }
    if (request.check_only) {
        spdlog::info("case {}: inputs and scene checked ({} mortar, {} fibre, {} boundary "
                     "particles); nothing written",
                     name, summary.particles.mortar, summary.particles.fibre,
                     summary.particles.boundary);
        return 0;
    }
    summary.wall_time_s =
        context.earlier_wall_time_s +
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
    if (std::filesystem::exists(out / "monitors.csv")) { // flow cases, whatever the status
        draw_plots("plot_run.py", out);                  // monitors.png, final.png
    }
    if (summary.status == "interrupted") {
        return exit_interrupted;
    }
    return summary.status == "ok" ? 0 : exit_unstable;
}

} // namespace ecc
