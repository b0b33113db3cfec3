#include "app/sweep_command.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/run_driver.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/plots.hpp"
#include "run/interruption.hpp"
#include "sweep/ranks.hpp"
#include "sweep/run_job.hpp"
#include "sweep/run_pool.hpp"
#include "sweep/sweep_plan.hpp"
#include "sweep/sweep_table.hpp"

namespace ecc {

namespace {

namespace fs = std::filesystem;

std::vector<sweep::Point> sweep_points(const SweepOptions& options) {
    std::vector<sweep::Variable> variables;
    for (const std::string& option : options.vary) {
        variables.push_back(sweep::parse_variable(option));
        for (const std::string& assignment : options.assignments) {
            if (assignment.starts_with(variables.back().key + "=")) {
                throw InputError(fmt::format("--vary {}: the key is also given with --set {}",
                                             variables.back().key, assignment));
            }
        }
    }
    return sweep::make_points(variables, options.zip);
}

// Every point's inputs and scene, checked as `--check` does, before anything is written.
void check_points(const SweepOptions& options, const std::vector<sweep::Point>& points) {
    for (const sweep::Point& point : points) {
        RunRequest request;
        request.case_name = options.case_name;
        request.config_file = options.config_file;
        request.assignments = options.assignments;
        const auto values = point.assignments();
        request.assignments.insert(request.assignments.end(), values.begin(), values.end());
        try {
            check_run(request);
        } catch (const InputError& e) {
            throw InputError(fmt::format("sweep point {}: {}", point.name, e.what()));
        }
    }
}

} // namespace

int run_sweep_command(const SweepOptions& options) {
    sweep::Ranks ranks;
    const std::vector<sweep::Point> points = sweep_points(options);
    check_points(options, points);

    std::vector<std::size_t> mine; // this rank's points: every size-th from its rank
    for (std::size_t p = static_cast<std::size_t>(ranks.rank()); p < points.size();
         p += static_cast<std::size_t>(ranks.size())) {
        mine.push_back(p);
    }
    std::string my_rows;
    bool interrupted = false;
    std::exception_ptr failure;
    try {
        std::vector<sweep::Job> jobs;
        std::vector<std::size_t> job_points;
        std::size_t skipped = 0;
        for (const std::size_t p : mine) {
            const fs::path dir = options.out_dir / points[p].name;
            if (sweep::run_has_ended(dir)) {
                ++skipped;
                continue;
            }
            sweep::create_run_directory(dir);
            job_points.push_back(p);
        }
        const sweep::Layout l =
            sweep::choose_layout(options.jobs, options.threads, ranks.cores(), job_points.size());
        for (const std::size_t p : job_points) {
            std::vector<std::string> assignments = options.assignments;
            const auto values = points[p].assignments();
            assignments.insert(assignments.end(), values.begin(), values.end());
            jobs.push_back(sweep::job_for({options.case_name, options.config_file, assignments,
                                           options.out_dir / points[p].name, l.threads}));
        }
        spdlog::info("sweep {}: {} runs{}, {} to run ({} at a time, {} threads each){}",
                     options.case_name, mine.size(),
                     ranks.size() > 1 ? fmt::format(" on rank {} of {}", ranks.rank(), ranks.size())
                                      : std::string(),
                     jobs.size(), l.jobs, l.threads,
                     skipped > 0 ? fmt::format(", {} ended already", skipped) : std::string());

        const std::string label =
            ranks.size() > 1 ? fmt::format("sweep, rank {}", ranks.rank()) : std::string("sweep");
        clear_interruption();
        const InterruptionHandlers interruption_handlers;
        const auto start = std::chrono::steady_clock::now();
        const auto outcomes =
            sweep::run_jobs(sweep::this_program(), jobs, l.jobs, std::chrono::seconds(5),
                            [&](const std::vector<std::size_t>& running, std::size_t done) {
                                const std::chrono::duration<double> elapsed =
                                    std::chrono::steady_clock::now() - start;
                                spdlog::info("{}", sweep::progress_line(label, jobs, running, done,
                                                                        skipped, elapsed.count()));
                            });
        // Interrupted: a run was not started, or stopped at the signal (a signal after the
        // last run ended leaves a complete table).
        interrupted = std::any_of(outcomes.begin(), outcomes.end(), [](const auto& outcome) {
            return !outcome || outcome->exit_status == exit_interrupted;
        });

        nlohmann::json rows = nlohmann::json::array();
        for (const std::size_t p : mine) {
            const auto job = std::find(job_points.begin(), job_points.end(), p);
            std::optional<int> exit_status;
            if (job != job_points.end()) {
                if (const auto& outcome =
                        outcomes[static_cast<std::size_t>(job - job_points.begin())]) {
                    exit_status = outcome->exit_status;
                }
            }
            nlohmann::json row = sweep::to_json(
                sweep::read_row(points[p], options.out_dir / points[p].name, exit_status));
            row["point"] = p;
            rows.push_back(row);
        }
        my_rows = rows.dump();
    } catch (...) {
        failure = std::current_exception();
    }
    if (ranks.any(failure != nullptr)) { // every rank leaves together
        if (failure) {
            std::rethrow_exception(failure);
        }
        return exit_output; // another rank said why (a directory, a child that would not start)
    }
    interrupted = ranks.any(interrupted);

    const std::vector<std::string> texts = ranks.gather(my_rows);
    if (ranks.rank() != 0) {
        return interrupted ? exit_interrupted : 0;
    }
    std::vector<sweep::Row> table(points.size());
    for (const std::string& text : texts) {
        for (const nlohmann::json& row : nlohmann::json::parse(text)) {
            table[row.at("point").get<std::size_t>()] = sweep::row_from_json(row);
        }
    }
    std::vector<std::string> keys;
    for (const auto& [key, value] : points.front().values) {
        keys.push_back(key);
    }
    write_file_atomically(options.out_dir / "sweep.csv", sweep::table_csv(keys, table));
    draw_plots("plot_sweep.py", options.out_dir); // sweep.png
    const auto ok = std::count_if(table.begin(), table.end(),
                                  [](const sweep::Row& row) { return row.status == "ok"; });
    spdlog::info("sweep {}: {} of {} runs ok; table {}", options.case_name, ok, table.size(),
                 (options.out_dir / "sweep.csv").string());
    if (interrupted) {
        return exit_interrupted;
    }
    return ok == static_cast<long>(table.size()) ? 0 : exit_unstable;
}

} // namespace ecc
