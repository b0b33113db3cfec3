#include <cstdio>
#include <exception>
#include <memory>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/command_line.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    // The run log (progress lines, warnings, the phase table) goes to stderr, so that
    // stdout carries only what a command prints (--print-config, --list-cases).
    spdlog::set_default_logger(std::make_shared<spdlog::logger>(
        "", std::make_shared<spdlog::sinks::stderr_color_sink_mt>()));
    try {
        return ecc::run_command_line(argc, argv);
    } catch (const std::exception& e) { // past the commands' own handlers: a bug
        std::fprintf(stderr, "ecc_engine: internal error: %s\n", e.what());
        return ecc::exit_internal;
    }
}
