#pragma once
// The keys a case accepts: name, type, default, allowed range or choices, unit and a
// line of description. A case declares its schema once; the TOML loader, the --set
// parser, the resolved-config writer and --list-cases all read it from here.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ecc {

using Value = std::variant<double, std::int64_t, bool, std::string>;

enum class ValueType { real, integer, boolean, choice, text };

struct ParameterSpec {
    std::string key; // dotted for TOML tables, e.g. "material.rho0"
    ValueType type;
    Value default_value;
    std::string unit; // SI unit, empty when dimensionless
    std::string description;
    std::optional<double> min; // inclusive bounds for real and integer keys
    std::optional<double> max;
    std::vector<std::string> choices; // the allowed values of a choice key
};

class ParameterSchema {
public:
    ParameterSchema& real(std::string key, double value, std::string unit, std::string description,
                          std::optional<double> min = {}, std::optional<double> max = {});
    ParameterSchema& integer(std::string key, std::int64_t value, std::string description,
                             std::optional<double> min = {}, std::optional<double> max = {});
    ParameterSchema& boolean(std::string key, bool value, std::string description);
    ParameterSchema& choice(std::string key, std::string value, std::vector<std::string> choices,
                            std::string description);
    ParameterSchema& text(std::string key, std::string value, std::string description);

    const ParameterSpec* find(std::string_view key) const;
    const std::vector<ParameterSpec>& specs() const { return specs_; }

private:
    ParameterSchema& add(ParameterSpec spec);
    std::vector<ParameterSpec> specs_;
};

} // namespace ecc
