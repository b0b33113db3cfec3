#pragma once
// Building every case's scene under random --set values (issue 35): `ecc_engine --case C
// --set ... --check --out DIR` validates the inputs and builds the scene, then exits 0, or
// 2 with one line on stderr; never another status or a signal, and DIR is never created.
// The inputs, from a fixed seed, draw keys of the case's own schema with values in range
// (near the default, and the range's ends) and out of it (past an end, nan, inf, a word,
// an unknown choice). tests/app runs a short fuzz, tests/validation a longer one.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/case_registry.hpp"
#include "app/run_process_support.hpp"

namespace ecc::test {

struct FuzzPlan {
    int inputs_per_case = 6;
    std::uint64_t seed = 35;
    // Whether in-range values span each key's whole range (slower: a 100 m mould builds for
    // tens of seconds) or stay within a factor 4 of the default and at the range's
    // lower end, with dx no finer than its default unless far too fine to fit in memory.
    bool whole_range = false;
};

class CaseInputs {
public:
    CaseInputs(const ParameterSchema& schema, std::uint64_t seed, bool whole_range)
        : schema_(schema), random_(seed), whole_range_(whole_range) {}

    // One to three assignments, key=value.
    std::vector<std::string> next() {
        std::vector<std::string> assignments;
        const int n = 1 + static_cast<int>(uniform(0, 3));
        for (int k = 0; k < n; ++k) {
            const auto& specs = schema_.specs();
            const ParameterSpec& spec = specs[static_cast<std::size_t>(uniform(0, specs.size()))];
            assignments.push_back(spec.key + "=" + value_for(spec));
        }
        return assignments;
    }

private:
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(random_);
    }
    bool chance(double p) { return uniform(0, 1) < p; }

    std::string value_for(const ParameterSpec& spec) {
        if (chance(0.3)) { // out of range, or not a value of the type
            static const std::vector<std::string> garbage = {
                "nan", "inf", "-inf", "1e999", "abc", "", "1x", "'1'", "-1e300", "true"};
            if (spec.max && chance(0.4)) {
                return fmt::format("{}", *spec.max + std::max(1.0, std::abs(*spec.max)));
            }
            if (spec.min && chance(0.4)) {
                return fmt::format("{}", *spec.min - std::max(1.0, std::abs(*spec.min)));
            }
            if (!spec.choices.empty() && chance(0.5)) {
                return "nosuch";
            }
            return garbage[static_cast<std::size_t>(uniform(0, garbage.size()))];
        }
        switch (spec.type) {
        case ValueType::boolean:
            return chance(0.5) ? "true" : "false";
        case ValueType::choice:
            return spec.choices[static_cast<std::size_t>(uniform(0, spec.choices.size()))];
        case ValueType::text:
            return "fuzz";
        case ValueType::real:
        case ValueType::integer:
            break;
        }
        const double value = in_range(spec);
        return spec.type == ValueType::integer ? fmt::format("{}", std::llround(value))
                                               : fmt::format("{}", value);
    }

    double in_range(const ParameterSpec& spec) {
        const double lo = spec.min.value_or(-1e6), hi = spec.max.value_or(1e6);
        const double given = spec.type == ValueType::real
                                 ? std::get<double>(spec.default_value)
                                 : static_cast<double>(std::get<std::int64_t>(spec.default_value));
        if (spec.key == "dx" && !whole_range_) { // the memory probe's side, or coarser
            return chance(0.3) ? lo : std::min(hi, given * std::pow(2.0, uniform(1, 3)));
        }
        if (whole_range_ && chance(0.5)) {
            return lo > 0 ? std::exp(uniform(std::log(lo), std::log(hi))) : uniform(lo, hi);
        }
        if (chance(0.2)) {
            return whole_range_ && chance(0.5) ? hi : lo;
        }
        const double near = given == 0 ? uniform(0, 1) : given * std::pow(2.0, uniform(-2, 2));
        return std::clamp(near, lo, hi);
    }

    const ParameterSchema& schema_;
    std::mt19937_64 random_;
    bool whole_range_;
};

// Runs the plan over every registered case; returns how many inputs it tried.
inline int fuzz_case_checks(const FuzzPlan& plan) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("ecc_check_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path out = dir / "out", err = dir / "err.txt";
    int tried = 0, zero = 0, two = 0;
    for (const CaseDefinition& definition : CaseRegistry::instance().cases()) {
        const ParameterSchema schema = definition.parameters();
        CaseInputs inputs(schema, plan.seed + static_cast<std::uint64_t>(tried), plan.whole_range);
        for (int k = 0; k < plan.inputs_per_case; ++k) {
            std::vector<std::string> arguments = {"--case",     definition.name, "--check", "--out",
                                                  out.string(), "--threads",     "1"};
            std::string shown = definition.name;
            for (const std::string& assignment : inputs.next()) {
                arguments.insert(arguments.end(), {"--set", assignment});
                shown += " --set " + assignment;
            }
            const int status = run(arguments, err);
            const std::string message = slurp(err);
            ++tried;
            EXPECT_TRUE(status == 0 || status == 2)
                << "status " << status << " on " << shown << "\n"
                << message;
            EXPECT_FALSE(fs::exists(out)) << "wrote " << out << " on " << shown;
            if (status == 2) {
                ++two;
                EXPECT_EQ(line_count(message), 1u) << shown << "\n" << message;
            } else if (status == 0) {
                ++zero;
            }
            fs::remove_all(out);
        }
    }
    fs::remove_all(dir);
    std::printf("case check fuzz: %d inputs over %zu cases: %d built (exit 0), %d refused "
                "(exit 2)\n",
                tried, CaseRegistry::instance().cases().size(), zero, two);
    EXPECT_GT(zero, 0);
    EXPECT_GT(two, 0);
    return tried;
}

} // namespace ecc::test
