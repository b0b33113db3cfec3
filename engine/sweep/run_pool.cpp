#include "sweep/run_pool.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.hpp"
#include "run/interruption.hpp"

extern char** environ;

namespace ecc::sweep {

namespace {

struct Running {
    std::size_t job;
    pid_t pid;
};

// Hands each running child one SIGINT (it checkpoints and exits) and waits for them.
void interrupt_and_wait(const std::vector<Running>& running) {
    for (const Running& r : running) {
        ::kill(-r.pid, SIGINT);
    }
    for (const Running& r : running) {
        while (::waitpid(r.pid, nullptr, 0) == -1 && errno == EINTR) {
        }
    }
}

pid_t start_child(const std::filesystem::path& program, const Job& job) {
    const int log = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log < 0) {
        throw OutputError(fmt::format("cannot open the run log '{}': {}", job.log.string(),
                                      std::strerror(errno)));
    }
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_adddup2(&files, log, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&files, log, STDERR_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setpgroup(&attributes, 0); // a group of its own: no terminal SIGINT
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);

    std::vector<std::string> words{program.string()};
    words.insert(words.end(), job.arguments.begin(), job.arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words) {
        argv.push_back(word.data());
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int error =
        ::posix_spawn(&pid, program.c_str(), &files, &attributes, argv.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&files);
    ::close(log);
    if (error != 0) {
        throw OutputError(
            fmt::format("cannot start '{}': {}", program.string(), std::strerror(error)));
    }
    return pid;
}

int exit_status_of(int wait_status) {
    if (WIFEXITED(wait_status)) {
        return WEXITSTATUS(wait_status);
    }
    return WIFSIGNALED(wait_status) ? 128 + WTERMSIG(wait_status) : 128;
}

} // namespace

Layout choose_layout(std::optional<int> jobs, std::optional<int> threads, int cores,
                     std::size_t runs) {
    if (jobs && threads) {
        return {*jobs, *threads};
    }
    if (jobs) {
        return {*jobs, std::max(1, cores / *jobs)};
    }
    if (threads) {
        return {std::max(1, cores / *threads), *threads};
    }
    const int n = std::max(1, std::min(cores, static_cast<int>(std::min<std::size_t>(runs, 1024))));
    return {n, std::max(1, cores / n)};
}

std::filesystem::path this_program() {
    return std::filesystem::read_symlink("/proc/self/exe");
}

std::vector<std::optional<JobOutcome>>
run_jobs(const std::filesystem::path& program, const std::vector<Job>& jobs, int concurrency,
         std::chrono::milliseconds report_interval,
         const std::function<void(const std::vector<std::size_t>&, std::size_t)>& report) {
    std::vector<std::optional<JobOutcome>> outcomes(jobs.size());
    std::vector<Running> running;
    std::size_t next = 0, finished = 0;
    bool interrupting = false;
    auto last_report = std::chrono::steady_clock::now();
    while (next < jobs.size() || !running.empty()) {
        if (interruption_requested() && !interrupting) {
            interrupting = true;
            for (const Running& r : running) {
                ::kill(-r.pid, SIGINT);
            }
        }
        while (!interrupting && next < jobs.size() &&
               static_cast<int>(running.size()) < concurrency) {
            try {
                running.push_back({next, start_child(program, jobs[next])});
            } catch (...) { // no child left behind, each resumable
                interrupt_and_wait(running);
                throw;
            }
            ++next;
        }
        if (interrupting && next < jobs.size()) {
            next = jobs.size(); // the rest stay unstarted
        }
        for (auto r = running.begin(); r != running.end();) {
            int status = 0;
            const pid_t done = ::waitpid(r->pid, &status, WNOHANG);
            if (done == r->pid) {
                outcomes[r->job] = JobOutcome{exit_status_of(status)};
                r = running.erase(r);
                ++finished;
            } else {
                ++r;
            }
        }
        const auto now = std::chrono::steady_clock::now();
        if (now - last_report >= report_interval && !running.empty()) {
            last_report = now;
            std::vector<std::size_t> indices;
            for (const Running& r : running) {
                indices.push_back(r.job);
            }
            report(indices, finished);
        }
        if (!running.empty()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
    return outcomes;
}

double reported_progress(const std::filesystem::path& log) {
    std::ifstream in(log, std::ios::binary);
    if (!in) {
        return 0;
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    const std::streamoff tail = std::min<std::streamoff>(size, 8192);
    in.seekg(size - tail);
    std::string text(static_cast<std::size_t>(tail), '\0');
    in.read(text.data(), tail);
    // The run loop's progress line (run/flow_run.cpp): "] t = 1.2 / 12.5 s, ...".
    const std::size_t at = text.rfind("] t = ");
    double t = 0, t_end = 0;
    if (at == std::string::npos ||
        std::sscanf(text.c_str() + at, "] t = %lf / %lf s", &t, &t_end) != 2 || t_end <= 0) {
        return 0;
    }
    return std::min(1.0, t / t_end);
}

std::string progress_line(std::string_view label, const std::vector<Job>& jobs,
                          const std::vector<std::size_t>& running, std::size_t finished,
                          std::size_t ended_before, double elapsed_s) {
    std::string line = fmt::format("{}: {}/{} runs done", label, ended_before + finished,
                                   ended_before + jobs.size());
    double fractions = 0;
    for (std::size_t i = 0; i < running.size(); ++i) {
        const Job& job = jobs[running[i]];
        const double f = reported_progress(job.log);
        fractions += f;
        line += fmt::format("{} {} {:.0f} %", i == 0 ? "; running" : ",",
                            job.log.parent_path().filename().string(), 100 * f);
    }
    const double rate = (static_cast<double>(finished) + fractions) / elapsed_s;
    const double left = static_cast<double>(jobs.size() - finished) - fractions;
    if (rate > 0) {
        line += fmt::format("; ETA {:.0f} s", left / rate);
    }
    return line;
}

} // namespace ecc::sweep
