#pragma once
// A case's resolved configuration: the case's schema defaults, overridden by a TOML
// file (--config), overridden by --set key=value. Every value is type- and range-
// checked against the schema when it is applied; a bad one throws InputError with one
// line naming the key and, for a file, file:line.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "config/parameter_schema.hpp"

namespace ecc {

class Config {
public:
    Config(std::string case_name, ParameterSchema schema);

    // Applies every key of a TOML file. A top-level `case = "name"` must name this case.
    void apply_file(const std::filesystem::path& file);
    // Applies one "key=value" assignment; the value is read as the key's type.
    void apply_assignment(std::string_view assignment);

    double real(std::string_view key) const;
    std::int64_t integer(std::string_view key) const;
    bool boolean(std::string_view key) const;
    const std::string& text(std::string_view key) const; // choice and text keys

    const std::string& case_name() const { return case_name_; }
    const ParameterSchema& schema() const { return schema_; }

    // The full configuration as TOML (with `case = ...`), rerunnable as it is.
    std::string to_toml() const;

    // The `case` key of a TOML file, if it has one (InputError if unreadable/malformed).
    static std::optional<std::string> case_name_in_file(const std::filesystem::path& file);

private:
    const Value& value(std::string_view key, ValueType expected) const;
    void set(const ParameterSpec& spec, Value v, const std::string& where);

    std::string case_name_;
    ParameterSchema schema_;
    std::map<std::string, Value, std::less<>> values_;
};

} // namespace ecc
