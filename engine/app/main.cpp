#include <memory>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/command_line.hpp"

int main(int argc, char** argv) {
    // The run log (progress lines, warnings, the phase table) goes to stderr, so that
    // stdout carries only what a command prints (--print-config, --list-cases).
    spdlog::set_default_logger(std::make_shared<spdlog::logger>(
        "", std::make_shared<spdlog::sinks::stderr_color_sink_mt>()));
    return ecc::run_command_line(argc, argv);
}
