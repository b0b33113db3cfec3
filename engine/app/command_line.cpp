#include "app/command_line.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/analyse_command.hpp"
#include "app/bridging_command.hpp"
#include "app/calibrate_command.hpp"
#include "app/case_registry.hpp"
#include "app/run_driver.hpp"
#include "app/sweep_command.hpp"
#include "core/error.hpp"

namespace ecc {

namespace {

void list_cases() {
    const auto& registry = CaseRegistry::instance();
    fmt::print("Built-in cases (ecc_engine --case NAME):\n");
    for (const auto& c : registry.cases()) {
        fmt::print("  {:<24} {}\n", c.name, c.description);
    }
}

void report_error(std::string_view message) {
    fmt::print(stderr, "ecc_engine: error: {}\n", message);
}

// Runs a command, turning the user-facing errors into their one line and exit status. Any
// other exception is a bug: its own line and status, never a bare terminate.
template <class Command>
int reporting_errors(Command&& command) {
    try {
        return command();
    } catch (const InputError& e) {
        report_error(e.what());
        return exit_bad_input;
    } catch (const OutputError& e) {
        report_error(e.what());
        return exit_output;
    } catch (const std::exception& e) {
        std::string message = e.what();
        std::replace(message.begin(), message.end(), '\n', ' '); // one line
        fmt::print(stderr, "ecc_engine: internal error: {}\n", message);
        return exit_internal;
    }
}

// The top-level options that only a case run reads: given with a subcommand they would be
// ignored, so they are refused.
std::optional<std::string> run_option_given(const std::vector<const CLI::Option*>& options) {
    for (const CLI::Option* option : options) {
        if (option->count() > 0) {
            return option->get_name();
        }
    }
    return std::nullopt;
}

constexpr const char* help_footer =
    "Keys: --list-cases names the cases; --case NAME --print-config prints a case's keys with\n"
    "their values, units and ranges or choices (set them with --set key=value or --config).\n"
    "Exit status: 0 ok; 2 bad input (one line naming the key; nothing written); 3 the run\n"
    "went unstable; 4 an output cannot be written; 5 internal error (a bug: please report\n"
    "it); 130 interrupted (continue with --restart RUN_DIR).";

} // namespace

int run_command_line(int argc, char** argv) {
    CLI::App app{"ecc_engine: SPH simulation of fresh fibre-reinforced ECC in the tests and "
                 "castings concrete engineers run.",
                 "ecc_engine"};
    app.set_version_flag("--version", fmt::format("ecc_engine {}", ECC_VERSION));
    app.footer(help_footer);

    RunRequest request;
    request.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool list = false;
    std::string config_file, out_dir, restart_dir;
    std::int64_t seed = 0;

    auto* case_option =
        app.add_option("--case", request.case_name, "Built-in case to run (see --list-cases)");
    auto* config_option =
        app.add_option("--config", config_file, "TOML file overriding the case's defaults")
            ->check(CLI::ExistingFile);
    auto* set_option =
        app.add_option("--set", request.assignments,
                       "Override one key: --set key=value (repeatable; applied after --config)")
            ->allow_extra_args(false);
    auto* threads_option =
        app.add_option("--threads", request.threads, "Worker threads (default: all cores)")
            ->check(CLI::Range(1, 1024));
    auto* out_option =
        app.add_option("--out", out_dir, "Output directory (default runs/<case>-<UTC timestamp>)");
    auto* seed_option =
        app.add_option("--seed", seed, "Random seed of the case (overrides the `seed` key)");
    app.add_flag("--list-cases", list, "List the built-in cases and exit");
    auto* print_option = app.add_flag(
        "--print-config", request.print_config_only,
        "Print the case's resolved configuration as TOML (with units, ranges, choices) and exit");
    auto* check_option = app.add_flag(
        "--check", request.check_only,
        "Check the inputs and build the case's scene, then exit (0, or 2 with the error) "
        "without writing anything");
    auto* overwrite_option = app.add_flag(
        "--overwrite", request.overwrite,
        "Replace the run in an --out directory that holds one (its files are removed first)");
    auto* restart_option =
        app.add_option("--restart", restart_dir,
                       "Continue the run in RUN_DIR from its checkpoint.bin (with its config.toml)")
            ->excludes("--case", "--config", "--set", "--seed", "--out", "--print-config",
                       "--overwrite");
    const std::vector<const CLI::Option*> run_options = {
        case_option, config_option, set_option,   threads_option,   out_option,
        seed_option, print_option,  check_option, overwrite_option, restart_option};

    BridgingCommandOptions bridging;
    std::string angles = "0:90", bridging_out;
    std::optional<double> tau0, g_d, snubbing, slip_hardening;
    CLI::App* bridging_command = app.add_subcommand(
        "bridging", "The fibre-bridging law sigma(delta) of a random fibre population");
    bridging_command->add_option("--vf", bridging.vf, "Fibre volume fraction (default 0.02)");
    bridging_command->add_option("--angles", angles, "Fibre angle range MIN:MAX, degrees (0:90)");
    bridging_command->add_option("--dist", bridging.dist,
                                 "Angle density: uniform (default) or sin");
    bridging_command->add_option("--out", bridging_out,
                                 "Output directory (default runs/bridging-<UTC timestamp>)");
    bridging_command->add_option("--tau0", tau0, "Frictional bond tau_0, Pa (default: table)");
    bridging_command->add_option("--gd", g_d, "Chemical bond G_d, J/m^2 (default: table)");
    bridging_command->add_option("--snubbing", snubbing, "Snubbing coefficient f (default: table)");
    bridging_command->add_option("--slip-hardening", slip_hardening,
                                 "Slip-hardening coefficient beta (default: table)");

    AnalyseCommandOptions analyse;
    std::string analyse_run_dir, analyse_box, analyse_out;
    CLI::App* analyse_command = app.add_subcommand(
        "analyse", "Sections analysis of a run's last snapshot: fibre orientation, counts and "
                   "bridging strength per section");
    analyse_command->add_option("RUN_DIR", analyse_run_dir, "Run directory (with snapshots.pvd)")
        ->required();
    auto* box_option = analyse_command->add_option(
        "--box", analyse_box,
        "Specimen box xmin:xmax,ymin:ymax,zmin:zmax, m (default: a casting run's specimen, "
        "from RUN_DIR/config.toml)");
    double fibre_length = 0, vf = 0, section_spacing = 0, layer_spacing = 0;
    auto* fibre_length_option = analyse_command->add_option(
        "--fibre-length", fibre_length,
        "Initial (straight) length of the simulated fibres, m (default: the run's, else 0.012)");
    auto* vf_option = analyse_command->add_option(
        "--vf", vf, "Fibre volume fraction (default: the run's, else 0.02)");
    auto* section_spacing_option = analyse_command->add_option(
        "--section-spacing", section_spacing,
        "Spacing s_x of the vertical sections, m (default: the run's, else 0.002)");
    auto* layer_spacing_option = analyse_command->add_option(
        "--layer-spacing", layer_spacing,
        "Spacing s_z of the horizontal layers, m (default: the run's, else 0.004)");
    analyse_command->add_option("--out", analyse_out,
                                "Output directory (default RUN_DIR/analysis)");

    SweepOptions sweep;
    std::string sweep_config;
    int sweep_jobs = 1, sweep_threads = 1;
    CLI::App* sweep_command = app.add_subcommand(
        "sweep", "A case run at every point of --vary lists (full factorial, or --zip), each in "
                 "its own run directory; resumable; DIR/sweep.csv and DIR/sweep.png");
    sweep_command->add_option("--case", sweep.case_name, "Built-in case to run")->required();
    sweep_command
        ->add_option("--vary", sweep.vary, "KEY=V1,V2,...: the values of one key (repeatable)")
        ->required()
        ->allow_extra_args(false);
    sweep_command->add_flag("--zip", sweep.zip,
                            "Pair the --vary lists element-wise instead of their full factorial");
    auto* sweep_config_option =
        sweep_command->add_option("--config", sweep_config, "TOML file for every run")
            ->check(CLI::ExistingFile);
    sweep_command->add_option("--set", sweep.assignments, "key=value for every run (repeatable)")
        ->allow_extra_args(false);
    auto* sweep_jobs_option =
        sweep_command->add_option("--jobs", sweep_jobs, "Runs at once (default: see --threads)")
            ->check(CLI::Range(1, 1024));
    auto* sweep_threads_option =
        sweep_command
            ->add_option("--threads", sweep_threads,
                         "Threads a run (default: jobs x threads = the cores)")
            ->check(CLI::Range(1, 1024));
    sweep_command->add_option("--out", sweep.out_dir, "The sweep's directory")->required();

    CalibrateOptions calibrate;
    int calibrate_jobs = 1, calibrate_threads = 1;
    CLI::App* calibrate_command = app.add_subcommand(
        "calibrate", "Fit case keys (tau_B, mu_B, ...) to measured indices: FILE.toml names the "
                     "parameters, measurements and resolution ladder; DIR/calibration.json");
    calibrate_command->add_option("FILE", calibrate.file, "The calibration file (TOML)")
        ->required()
        ->check(CLI::ExistingFile);
    auto* calibrate_jobs_option =
        calibrate_command->add_option("--jobs", calibrate_jobs, "Runs at once (default: the cores)")
            ->check(CLI::Range(1, 1024));
    auto* calibrate_threads_option =
        calibrate_command
            ->add_option("--threads", calibrate_threads,
                         "Threads a run (default: jobs x threads = the cores)")
            ->check(CLI::Range(1, 1024));
    calibrate_command->add_option("--out", calibrate.out_dir, "The calibration's directory")
        ->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e); // --help, --version
    } catch (const CLI::ParseError& e) {
        report_error(e.what());
        return exit_bad_input;
    }

    for (const CLI::App* command :
         {bridging_command, analyse_command, sweep_command, calibrate_command}) {
        if (command->parsed()) {
            if (const auto option = run_option_given(run_options)) {
                report_error(fmt::format("{}: an option of a case run, not of `ecc_engine {}` "
                                         "(give it after the subcommand if it has one: "
                                         "ecc_engine {} --help)",
                                         *option, command->get_name(), command->get_name()));
                return exit_bad_input;
            }
        }
    }
    if (bridging_command->parsed()) {
        return reporting_errors([&] {
            const AngleRangeDeg range = parse_angle_range(angles);
            bridging.theta_min_deg = range.min;
            bridging.theta_max_deg = range.max;
            bridging.out_dir = bridging_out.empty() ? default_run_directory("bridging")
                                                    : std::filesystem::path(bridging_out);
            bridging.tau0_Pa = tau0;
            bridging.G_d_J_per_m2 = g_d;
            bridging.snubbing = snubbing;
            bridging.slip_hardening = slip_hardening;
            return run_bridging_command(bridging);
        });
    }
    if (analyse_command->parsed()) {
        return reporting_errors([&] {
            analyse.run_dir = analyse_run_dir;
            if (box_option->count() > 0) {
                analyse.box = parse_specimen_box(analyse_box);
            }
            const auto given = [](const CLI::Option* option, double value) {
                return option->count() > 0 ? std::optional<double>(value) : std::nullopt;
            };
            analyse.fibre_length = given(fibre_length_option, fibre_length);
            analyse.vf = given(vf_option, vf);
            analyse.section_spacing = given(section_spacing_option, section_spacing);
            analyse.layer_spacing = given(layer_spacing_option, layer_spacing);
            analyse.out_dir = analyse_out;
            return run_analyse_command(analyse);
        });
    }
    if (sweep_command->parsed()) {
        return reporting_errors([&] {
            if (sweep_config_option->count() > 0) {
                sweep.config_file = sweep_config;
            }
            if (sweep_jobs_option->count() > 0) {
                sweep.jobs = sweep_jobs;
            }
            if (sweep_threads_option->count() > 0) {
                sweep.threads = sweep_threads;
            }
            return run_sweep_command(sweep);
        });
    }
    if (calibrate_command->parsed()) {
        return reporting_errors([&] {
            if (calibrate_jobs_option->count() > 0) {
                calibrate.jobs = calibrate_jobs;
            }
            if (calibrate_threads_option->count() > 0) {
                calibrate.threads = calibrate_threads;
            }
            return run_calibrate_command(calibrate);
        });
    }
    if (list) {
        list_cases();
        return 0;
    }
    if (!config_file.empty()) {
        request.config_file = config_file;
    }
    if (out_option->count() > 0) {
        request.out_dir = out_dir;
    }
    if (seed_option->count() > 0) {
        request.seed = seed;
    }
    if (!restart_dir.empty()) {
        request.restart_dir = restart_dir;
    }
    if (request.case_name.empty() && !request.config_file && !request.restart_dir) {
        report_error("--case NAME or --config FILE is required (ecc_engine --list-cases)");
        return exit_bad_input;
    }

    return reporting_errors([&] { return run_case(request); });
}

} // namespace ecc
