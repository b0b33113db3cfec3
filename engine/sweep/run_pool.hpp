#pragma once
// Whole runs as child processes, a given number at a time: the sweep's and calibration's
// way to use a machine's cores (calibration.md: "--jobs N runs at once, --threads T each").
// Each child is this program again, in a process group of its own, so that a Ctrl-C at
// the terminal reaches only the parent, which hands each running child one SIGINT: the
// child then writes its checkpoint and exits with 130, resumable (run/interruption.hpp).
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ecc::sweep {

struct Job {
    std::vector<std::string> arguments; // after the program's name
    std::filesystem::path log;          // the child's stdout and stderr, appended
};

struct JobOutcome {
    int exit_status = 0; // the child's exit status, or 128 + the signal that ended it
};

// How many runs at once and threads each (calibration.md: "default: jobs x threads = the
// cores"). Given both, they stand; given one, the other fills the cores; given neither, as
// many jobs as runs, up to the cores.
struct Layout {
    int jobs = 1;
    int threads = 1;
};
Layout choose_layout(std::optional<int> jobs, std::optional<int> threads, int cores,
                     std::size_t runs);

// This program's executable (/proc/self/exe).
std::filesystem::path this_program();

// Runs `jobs` with `program`, `concurrency` at a time, in order. Every `report_interval`
// it calls `report(running, finished)`: the indices of the running jobs, and how many have
// finished. Once an interruption is asked for (run/interruption.hpp), it starts no more
// jobs, hands each running one a SIGINT and waits for them. A job that was not started has
// no outcome. Throws OutputError when a log cannot be opened or a child cannot be started
// (after interrupting the running ones).
std::vector<std::optional<JobOutcome>>
run_jobs(const std::filesystem::path& program, const std::vector<Job>& jobs, int concurrency,
         std::chrono::milliseconds report_interval,
         const std::function<void(const std::vector<std::size_t>&, std::size_t)>& report);

// The simulated fraction a flow run's log last reported ("t = 1.2 / 12.5 s": 0.096), or
// 0 when it has reported none yet.
double reported_progress(const std::filesystem::path& log);

// The progress line of a pool's report: "<label>: 3/8 runs done; running 004-tau_B=120 43 %;
// ETA 40 s". A job is named by its log's directory; `ended_before`: runs that had ended
// before these jobs (counted as done); the ETA takes the pace of the jobs so far.
std::string progress_line(std::string_view label, const std::vector<Job>& jobs,
                          const std::vector<std::size_t>& running, std::size_t finished,
                          std::size_t ended_before, double elapsed_s);

} // namespace ecc::sweep
