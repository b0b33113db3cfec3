#include "io/plots.hpp"

#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>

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

} // namespace

bool draw_plots(std::string_view script, const std::filesystem::path& dir) {
    const std::string command =
        fmt::format("{} {} {} 2>&1", shell_quoted(ECC_PLOT_PYTHON),
                    shell_quoted((scripts_dir() / script).string()), shell_quoted(dir.string()));
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        spdlog::warn("plots: cannot run {}; the CSVs in {} are written", ECC_PLOT_PYTHON,
                     dir.string());
        return false;
    }
    std::string output;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) {
        output.append(buffer, n);
    }
    const int status = ::pclose(pipe);
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        spdlog::warn("plots: {} {} failed ({}); the CSVs in {} are written", ECC_PLOT_PYTHON,
                     script, last_line(output), dir.string());
        return false;
    }
    return true;
}

} // namespace ecc
