#include "io/plots.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

// ECC_PLOT_PYTHON and ECC_SCRIPTS_DIR are set by engine/CMakeLists.txt.

namespace ecc {

namespace {

std::filesystem::path scripts_dir() {
    return ECC_SCRIPTS_DIR;
}

// Single-quoted for /bin/sh.
std::string shell_quoted(std::string_view text) {
    std::string out = "'";
    for (const char c : text) {
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return out + "'";
}

// The last non-empty line of a program's output, to say in one line why it failed.
std::string last_line(std::string output) {
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) {
        output.pop_back();
    }
    if (output.empty()) {
        return "no output";
    }
    const std::size_t newline = output.rfind('\n');
    return newline == std::string::npos ? output : output.substr(newline + 1);
}

// The running plotting child, 0 when none (read by stop_plotting() in a signal handler).
std::atomic<pid_t> plotting_child{0};
static_assert(std::atomic<pid_t>::is_always_lock_free, "read in a signal handler");

} // namespace

bool draw_plots(std::string_view script, const std::filesystem::path& dir) {
    const std::string command =
        fmt::format("exec {} {} {} 2>&1", shell_quoted(ECC_PLOT_PYTHON),
                    shell_quoted((scripts_dir() / script).string()), shell_quoted(dir.string()));
    int out[2];
    const pid_t pid = ::pipe(out) == 0 ? ::fork() : -1;
    if (pid == 0) { // the child: its own process group, its output into the pipe
        ::setpgid(0, 0);
        ::dup2(out[1], 1);
        ::close(out[0]);
        ::close(out[1]);
        ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    if (pid < 0) {
        spdlog::warn("plots: cannot run {}; the CSVs in {} are written", ECC_PLOT_PYTHON,
                     dir.string());
        return false;
    }
    ::setpgid(pid, pid); // also here: the group exists before stop_plotting() may use it
    plotting_child.store(pid);
    ::close(out[1]);
    std::string output;
    char buffer[4096];
    for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) != 0;) {
        if (n > 0) {
            output.append(buffer, static_cast<std::size_t>(n));
        } else if (errno != EINTR) {
            break;
        }
    }
    ::close(out[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) == -1 && errno == EINTR) {
    }
    plotting_child.store(0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        spdlog::warn("plots: {} {} failed ({}); the CSVs in {} are written", ECC_PLOT_PYTHON,
                     script, last_line(output), dir.string());
        return false;
    }
    return true;
}

void stop_plotting() {
    const pid_t pid = plotting_child.load();
    if (pid > 0) {
        ::kill(-pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
    }
}

} // namespace ecc
