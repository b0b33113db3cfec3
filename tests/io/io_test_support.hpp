#pragma once
// Helpers shared by the output writer tests: a self-removing temporary directory, file
// reading, and the independent Python .vtu reader.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace ecc::test {

// A fresh directory under the system temporary directory, removed with its contents.
class TempDir {
public:
    TempDir() {
        std::random_device random;
        path_ = std::filesystem::temp_directory_path() /
                fmt::format("ecc_test_io_{}_{:08x}", ::getpid(), random());
        std::filesystem::create_directory(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs tests/io/read_vtu.py on the file and parses its JSON output.
inline nlohmann::json read_vtu(const std::filesystem::path& file) {
    const std::string command =
        fmt::format("'{}' '{}/io/read_vtu.py' '{}'", ECC_PYTHON_EXE, ECC_TESTS_DIR, file.string());
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        throw std::runtime_error("cannot run " + command);
    }
    std::string output;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) {
        output.append(buffer, n);
    }
    const int status = ::pclose(pipe);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw std::runtime_error(fmt::format("{} failed (status {})", command, status));
    }
    return nlohmann::json::parse(output);
}

// The array of that name in read_vtu's output; throws if there is none.
inline const nlohmann::json& vtu_array(const nlohmann::json& vtu, const std::string& name) {
    for (const nlohmann::json& a : vtu.at("arrays")) {
        if (a.at("name") == name) {
            return a;
        }
    }
    throw std::out_of_range("no array " + name);
}

inline std::uint64_t bits(double value) {
    return std::bit_cast<std::uint64_t>(value);
}

} // namespace ecc::test
