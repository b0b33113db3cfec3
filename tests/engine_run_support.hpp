#pragma once
// Running the ecc_engine executable from a test, as a user would, and reading what a run
// wrote.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/io_test_support.hpp"

namespace ecc::test {

struct Command {
    int exit_status = -1;
    std::string out;
    std::string err;
};

// Runs ecc_engine with the arguments (already shell-quoted where needed); its stdout and
// stderr go to files in `scratch`.
inline Command run_engine(const TempDir& scratch, const std::string& arguments) {
    const std::filesystem::path out = scratch / "stdout.txt";
    const std::filesystem::path err = scratch / "stderr.txt";
    const std::string command =
        fmt::format("'{}' {} >'{}' 2>'{}'", ECC_ENGINE_EXE, arguments, out.string(), err.string());
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

// The summary.json of a run directory.
inline nlohmann::json read_summary(const std::filesystem::path& run_dir) {
    std::ifstream in(run_dir / "summary.json");
    return nlohmann::json::parse(in);
}

// Runs a case (its arguments) on two threads into scratch / run_name, expects exit 0, and
// returns the run's summary.
inline nlohmann::json run_case_summary(const TempDir& scratch, const std::string& arguments,
                                       const std::string& run_name = "run") {
    const auto run = scratch / run_name;
    const Command c =
        run_engine(scratch, fmt::format("{} --threads 2 --out '{}'", arguments, run.string()));
    EXPECT_EQ(c.exit_status, 0) << c.err;
    return read_summary(run);
}

} // namespace ecc::test
