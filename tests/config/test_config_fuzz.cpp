// Bad input at scale (issue 7): 10,000 mutations of every built-in case's resolved
// configuration (values of the wrong type, out of range, missing and unknown keys,
// duplicated lines, truncations and garbage bytes) go through the TOML parser and the
// schema checks. Each either applies or throws InputError with one line that names the
// file; nothing else escapes, nothing hangs (the whole run is bounded in time).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/case_registry.hpp"
#include "config/config.hpp"
#include "core/error.hpp"

namespace ecc {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& l : lines) {
        text += l + "\n";
    }
    return text;
}

// One random mutation of a valid case file.
class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : random_(seed) {}

    std::string mutate(const std::string& valid) {
        std::vector<std::string> lines = split_lines(valid);
        const int kinds = 1 + pick(3); // one to three mutations
        for (int k = 0; k < kinds; ++k) {
            apply_one(lines);
        }
        std::string text = join_lines(lines);
        if (pick(8) == 0) { // garbage bytes anywhere
            const int n = 1 + pick(6);
            for (int i = 0; i < n; ++i) {
                text.insert(text.begin() + pick(static_cast<int>(text.size()) + 1),
                            static_cast<char>(pick(256)));
            }
        }
        if (pick(12) == 0) { // truncated
            text.resize(static_cast<std::size_t>(pick(static_cast<int>(text.size()) + 1)));
        }
        return text;
    }

private:
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }

    std::string random_value() {
        static const std::vector<std::string> values = {"0",
                                                        "-1",
                                                        "1e308",
                                                        "-1e308",
                                                        "1e-320",
                                                        "nan",
                                                        "inf",
                                                        "-inf",
                                                        "9223372036854775807",
                                                        "-9223372036854775808",
                                                        "99999999999999999999",
                                                        "0.5",
                                                        "true",
                                                        "false",
                                                        "'text'",
                                                        "\"\"",
                                                        "[1, 2]",
                                                        "[]",
                                                        "{ a = 1 }",
                                                        "1979-05-27",
                                                        "07:32:00",
                                                        "0x1F",
                                                        "0b101",
                                                        "1_000",
                                                        "'cubic_spline'",
                                                        "'wendland_c2'",
                                                        "\"\\u00e9\"",
                                                        "'a\\nb'",
                                                        "\"a\\nb\"",
                                                        "-0.0",
                                                        "+3",
                                                        "1e",
                                                        "..",
                                                        "'",
                                                        "\"unterminated",
                                                        "[[x]]",
                                                        "3.0e2"};
        return values[static_cast<std::size_t>(pick(static_cast<int>(values.size())))];
    }

    void apply_one(std::vector<std::string>& lines) {
        if (lines.empty()) {
            lines.push_back("x = 1");
            return;
        }
        const auto at = static_cast<std::size_t>(pick(static_cast<int>(lines.size())));
        std::string& line = lines[at];
        const auto eq = line.find('=');
        switch (pick(7)) {
        case 0: // another value (type or range)
        case 1:
            if (eq != std::string::npos) {
                line = line.substr(0, eq + 1) + " " + random_value();
            }
            break;
        case 2: // missing key
            lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at));
            break;
        case 3: { // unknown key, or a key in an unknown table
            static const std::vector<std::string> keys = {
                "no_such_key", "dxx", "material.rho", "\"quoted key\"", "\"a\\nb\"", "a.b.c"};
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at),
                         keys[static_cast<std::size_t>(pick(static_cast<int>(keys.size())))] +
                             " = " + random_value());
            break;
        }
        case 4: // duplicated line (a duplicate key)
        {
            const std::string copy = line; // not a reference into the vector it grows
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), copy);
        } break;
        case 5: { // a table header or a broken line
            std::string header = "[";
            header += pick(2) ? std::string("material]") : random_value();
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), header);
            break;
        }
        default: // the case line itself
            line = "case = " + random_value();
            break;
        }
    }

    std::mt19937_64 random_;
};

TEST(ConfigFuzz, TenThousandMutatedCaseFilesParseOrFailWithOneLine) {
    const auto& cases = CaseRegistry::instance().cases();
    ASSERT_FALSE(cases.empty());
    // In memory where the machine has it: the test measures the parser, not the disk.
    const fs::path dir =
        fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path file = dir / ("ecc_fuzz_" + std::to_string(::getpid()) + ".toml");
    Mutator mutator(20240607);
    constexpr int total = 10000;
    int accepted = 0, refused = 0;
    const auto start = std::chrono::steady_clock::now();
    std::vector<ParameterSchema> schemas;
    std::vector<std::string> valid;
    for (const CaseDefinition& c : cases) {
        schemas.push_back(c.parameters());
        valid.push_back(Config(c.name, schemas.back()).to_toml());
    }
    for (int k = 0; k < total; ++k) {
        const std::size_t i = static_cast<std::size_t>(k) % cases.size();
        const CaseDefinition& c = cases[i];
        const std::string text = mutator.mutate(valid[i]);
        {
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            out << text;
        }
        Config config(c.name, schemas[i]);
        try {
            config.apply_file(file);
            ++accepted;
        } catch (const InputError& e) {
            ++refused;
            const std::string message = e.what();
            ASSERT_FALSE(message.empty()) << text;
            ASSERT_EQ(message.find('\n'), std::string::npos)
                << "a message of more than one line: " << message << "\n--- input:\n"
                << text;
            ASSERT_EQ(message.rfind(file.string(), 0), 0u)
                << "the message does not start with the file: " << message;
        } catch (const std::exception& e) {
            FAIL() << "not an InputError: " << e.what() << "\n--- input:\n" << text;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fs::remove(file);
    std::printf("%d mutated configs: %d accepted, %d refused, %.2f s\n", total, accepted, refused,
                seconds);
    EXPECT_GT(accepted, total / 20); // missing keys and in-range values are accepted
    EXPECT_GT(refused, total / 2);
    EXPECT_LT(seconds, 30.0);
}

} // namespace
} // namespace ecc
