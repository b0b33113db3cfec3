#pragma once
// The catalogue of built-in cases. Each case in cases/ registers itself here with its
// name, a one-line description, its parameter schema (the defaults) and its run
// function. Cases that the spec names but that are not built yet are listed too, with
// what they wait for, so that `--case ubox` says so instead of "unknown case".
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/parameter_schema.hpp"
#include "io/run_summary.hpp"

namespace ecc {

// What a case's run function is given: its resolved configuration, the directory it
// writes into, and the summary it fills (indices, counts, steps, status).
struct RunContext {
    const Config& config;
    std::filesystem::path out_dir;
    int threads;
    RunSummary& summary;
};

struct CaseDefinition {
    std::string name;
    std::string description;
    std::function<ParameterSchema()> parameters; // the case's keys and their defaults
    std::function<void(RunContext&)> run;
};

struct PlannedCase {
    std::string name;
    std::string description;
    std::string waits_for; // what it needs before it can be built
};

class CaseRegistry {
public:
    static CaseRegistry& instance();

    void add(CaseDefinition definition);
    void add_planned(PlannedCase planned);

    const CaseDefinition* find(std::string_view name) const;
    const PlannedCase* find_planned(std::string_view name) const;
    const std::vector<CaseDefinition>& cases() const { return cases_; }
    const std::vector<PlannedCase>& planned() const { return planned_; }

private:
    std::vector<CaseDefinition> cases_;
    std::vector<PlannedCase> planned_;
};

// A static object of this type registers a case when the program starts:
//   const RegisterCase registered{{.name = "...", ...}};
struct RegisterCase {
    explicit RegisterCase(CaseDefinition definition) {
        CaseRegistry::instance().add(std::move(definition));
    }
};

} // namespace ecc
