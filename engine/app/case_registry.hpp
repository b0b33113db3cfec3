#pragma once
// The catalogue of built-in cases. Each case in cases/ registers itself here with its
// name, a one-line description, its parameter schema (the defaults) and its run
// function. Cases that the spec names but that are not built yet are listed too, with
// what they wait for, so that `--case ubox` says so instead of "unknown case".
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/sections_report.hpp"
#include "config/config.hpp"
#include "config/parameter_schema.hpp"
#include "io/run_summary.hpp"
#include "run/run_context.hpp"

namespace ecc {

// A casting case's sections analysis of its specimen, for a run with a given resolved
// configuration: what `ecc_engine analyse RUN_DIR` repeats on that run's snapshot.
struct SpecimenAnalysis {
    analysis::SectionsReportInputs inputs; // the specimen box, spacings and material
    int dimension = 3;                     // a 2D run's fibres go into the box's middle plane
    double fibre_length = 0.0;             // the fibres' initial (straight) length [m]
};

struct CaseDefinition {
    std::string name;
    std::string description;
    std::function<ParameterSchema()> parameters; // the case's keys and their defaults
    std::function<void(RunContext&)> run;
    // Casting cases only (empty otherwise): their specimen analysis of a run.
    std::function<SpecimenAnalysis(const Config&)> specimen_analysis = {};
    // The workability tests' own indices (summary.json), the ones `ecc_engine calibrate`
    // fits to a measurement; empty for cases that are not such tests.
    std::vector<std::string> indices = {};
    // An exact solution's value of `key` for a measured `index` (calibration.md: "First
    // guesses from the exact solutions"), if the case has one for that pair.
    std::function<std::optional<double>(const Config&, const std::string& index,
                                        const std::string& key, double measured)>
        first_guess = {};
};

class CaseRegistry {
public:
    static CaseRegistry& instance();

    void add(CaseDefinition definition);

    const CaseDefinition* find(std::string_view name) const;
    const std::vector<CaseDefinition>& cases() const { return cases_; }

private:
    std::vector<CaseDefinition> cases_;
};

// A static object of this type registers a case when the program starts:
//   const RegisterCase registered{{.name = "...", ...}};
struct RegisterCase {
    explicit RegisterCase(CaseDefinition definition) {
        CaseRegistry::instance().add(std::move(definition));
    }
};

} // namespace ecc
